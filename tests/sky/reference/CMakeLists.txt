# Tests of `reference` as a model (core/sky/reference); the solver's own are in tests/radiative.
skyrender_add_gtest(sky_reference_tests SOURCES reference_model_test.cpp LIBS sr_sky_reference)
