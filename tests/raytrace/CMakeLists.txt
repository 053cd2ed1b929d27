# tests of raytrace: the heightfield geometry and fBm terrain, the heightmap loader (files it
# writes itself into a temporary folder), the tracer against analytic and brute-force references.
skyrender_add_gtest(raytrace_tests
  SOURCES heightfield_test.cpp heightmap_loader_test.cpp terrain_tracer_test.cpp
  LIBS sr_raytrace OpenImageIO::OpenImageIO TBB::tbb)
# The renderer's ray-cast pass (core/render/frame_cast.cpp, which drives the tracer) against a
# straightforward reference of the same rays: kinds and distances to the bit.
skyrender_add_gtest(frame_cast_tests SOURCES frame_cast_test.cpp LIBS sr_render)
