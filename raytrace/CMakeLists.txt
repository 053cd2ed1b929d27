# The ray-casting layer (sr_raytrace): the Embree scene of a terrain heightfield (core/terrain/)
# and the 16-ray packet tracer. Nothing outside this folder includes an Embree header; see
# docs/raytrace.md.
add_library(sr_raytrace STATIC
  embree_scene.cpp        # device, buffers, BVH build (internal)
  terrain_tracer.cpp)     # TerrainTracer: 16-ray packets
target_link_libraries(sr_raytrace
  PUBLIC sr_terrain sr_common glm::glm
  PRIVATE embree TBB::tbb skyrender_warnings)
