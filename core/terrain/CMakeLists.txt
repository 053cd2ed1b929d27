# Terrain heightfields (sr_terrain): the fBm generator, heightmap files (OIIO), map <-> world,
# sampling and normals. No Embree here: raytrace/ casts rays against what this builds.
add_library(sr_terrain STATIC
  heightfield.cpp         # Heightfield geometry: map <-> world, sampling, normals
  fbm_terrain.cpp         # make_fbm_heightfield: the default terrain
  heightmap_loader.cpp)   # load_heightmap through OIIO
target_link_libraries(sr_terrain PUBLIC sr_common glm::glm PRIVATE OpenImageIO::OpenImageIO TBB::tbb skyrender_warnings)
# The terrain's bytes must not depend on the machine: no fused multiply-add contraction there.
set_source_files_properties(fbm_terrain.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>")
