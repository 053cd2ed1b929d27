# Tests of core/terrain: the heightfield geometry and fBm terrain, the heightmap loader (files it
# writes itself into a temporary folder).
skyrender_add_gtest(terrain_tests SOURCES heightfield_test.cpp heightmap_loader_test.cpp
                    LIBS sr_terrain OpenImageIO::OpenImageIO TBB::tbb)
