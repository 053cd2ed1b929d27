# Tests of core/common: the float lanes (Float4, Float8) and the fast math on them, against the
# scalar forms bit for bit. The kernels they exercise are header-only; the lane tests cover Float8
# too where the kernels are built for AVX2.
skyrender_add_gtest(common_test SOURCES float4_test.cpp LIBS sr_common)
set_source_files_properties(float4_test.cpp PROPERTIES COMPILE_OPTIONS "${SKYRENDER_KERNEL_OPTIONS}")
# The cache entries' cross-process lock (core/common/file_lock.h).
skyrender_add_gtest(file_lock_test SOURCES file_lock_test.cpp LIBS sr_common)
