# Benchmarks of a whole frame and its stages at 1280x720 on the demo scene: the renderer's ray-cast
# pass against raw Embree packets on the same rays, each model's frame, the writers.
add_executable(render_bench ${CMAKE_CURRENT_LIST_DIR}/render_bench.cpp)
target_link_libraries(render_bench PRIVATE sr_render sr_sky sr_raytrace embree TBB::tbb benchmark::benchmark skyrender_warnings)
target_compile_definitions(render_bench PRIVATE SKYRENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Fixed work for instruction counts (scripts/callgrind.sh).
add_executable(frame_instructions ${CMAKE_CURRENT_LIST_DIR}/frame_instructions.cpp)
target_link_libraries(frame_instructions PRIVATE sr_render sr_sky TBB::tbb skyrender_warnings)
target_compile_definitions(frame_instructions PRIVATE SKYRENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
