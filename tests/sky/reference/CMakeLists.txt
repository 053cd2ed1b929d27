# Tests of `reference` as a model (core/sky/reference); the solver's own are in tests/radiative.
# The tests share one disk cache of coarse tables in the build tree (each test is its own process).
skyrender_add_gtest(sky_reference_tests SOURCES reference_model_test.cpp LIBS sr_sky_reference
                    DEFINITIONS SKYRENDER_TEST_TABLE_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/table-cache" COST 30)
