# Tests of the models (core/sky): what every model shares (the batch forms against the
# per-direction ones, through the registry), `none`, then each family in its folder.
skyrender_add_gtest(sky_tests SOURCES model_batch_test.cpp none_model_test.cpp LIBS sr_sky)
# The lane tests of model_batch_test.cpp run the kernels at the build's width.
set_source_files_properties(model_batch_test.cpp PROPERTIES COMPILE_OPTIONS "${SKYRENDER_KERNEL_OPTIONS}")
add_subdirectory(analytic)
add_subdirectory(reference)
add_subdirectory(perez_lut)
add_subdirectory(precomputed)
