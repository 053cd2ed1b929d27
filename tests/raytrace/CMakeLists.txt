# Tests of raytrace/: the tracer against analytic and brute-force references.
skyrender_add_gtest(raytrace_tests SOURCES terrain_tracer_test.cpp LIBS sr_raytrace OpenImageIO::OpenImageIO TBB::tbb)
