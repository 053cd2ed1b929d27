# Benchmarks of the ray-casting layer: BVH build, primary rays (raw Embree vs TerrainTracer).
# It includes raytrace/embree_scene.h (internal to raytrace/) for the raw Embree baselines.
add_executable(raytrace_bench ${CMAKE_CURRENT_LIST_DIR}/raytrace_bench.cpp)
target_link_libraries(raytrace_bench PRIVATE sr_raytrace sr_terrain embree TBB::tbb benchmark::benchmark skyrender_warnings)
