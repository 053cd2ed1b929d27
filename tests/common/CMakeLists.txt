# tests of common
skyrender_add_gtest(common_test SOURCES float4_test.cpp LIBS sr_models)
