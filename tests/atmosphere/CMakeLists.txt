# Tests of the reference atmosphere (sr_atmosphere) against docs/spec/reference-atmosphere.md.
skyrender_add_gtest(atmosphere_tests SOURCES atmosphere_test.cpp aerosol_test.cpp LIBS sr_atmosphere)
