# Tests of core/fit (label slow: each fit builds tens of solvers): a known atmosphere recovered from
# its own sky, and the shared scans predicting one another.
skyrender_add_gtest(fit_tests SOURCES atmosphere_fit_test.cpp LIBS sr_fit sr_radiative sr_measured LABELS slow TIMEOUT 900 COST 80)
