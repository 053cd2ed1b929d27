# Tests of `precomputed` (core/sky/precomputed). The fast ones use coarse tables (of the model and
# of the reference solver beneath), cached in their own folder; the accuracy ones the default
# tables of the reference atmosphere, in the tests' shared cache (the golden scenes at T = 3 use them).
skyrender_add_gtest(sky_precomputed_tests SOURCES precomputed_model_test.cpp LIBS sr_sky_precomputed
                    DEFINITIONS SKYRENDER_TEST_TABLE_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/table-cache" COST 30)
skyrender_add_gtest(sky_precomputed_accuracy_tests SOURCES precomputed_accuracy_test.cpp LIBS sr_sky_precomputed
                    DEFINITIONS SKYRENDER_TEST_TABLE_CACHE_DIR="${SKYRENDER_TEST_TABLE_DIR}"
                    LABELS slow TIMEOUT 1200 COST 60)
# The lane-width test (FourAndEightLanesGiveTheSameBits) needs the kernels' options for Float8.
set_source_files_properties(precomputed_accuracy_test.cpp PROPERTIES COMPILE_OPTIONS "${SKYRENDER_KERNEL_OPTIONS}")
