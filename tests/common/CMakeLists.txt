# tests of common
skyrender_add_gtest(common_test SOURCES float4_test.cpp LIBS sr_models)
# The lane tests cover Float8 too where the kernels are built for AVX2.
set_source_files_properties(float4_test.cpp PROPERTIES COMPILE_OPTIONS "${SKYRENDER_KERNEL_OPTIONS}")
