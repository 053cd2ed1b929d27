# Tests of `precomputed` (core/sky/precomputed). The fast ones use coarse tables (of the model and
# of the reference solver beneath), the accuracy ones the default tables; both cached on disk in the
# build tree (ctest runs each test in its own process).
skyrender_add_gtest(sky_precomputed_tests SOURCES precomputed_model_test.cpp LIBS sr_sky_precomputed
                    DEFINITIONS SKYRENDER_TEST_TABLE_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/table-cache")
skyrender_add_gtest(sky_precomputed_accuracy_tests SOURCES precomputed_accuracy_test.cpp LIBS sr_sky_precomputed
                    DEFINITIONS SKYRENDER_TEST_TABLE_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/table-cache"
                    LABELS slow TIMEOUT 1200)
