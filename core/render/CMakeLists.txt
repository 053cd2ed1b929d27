add_library(sr_render STATIC frame_cast.cpp frame_plan.cpp frame_renderer.cpp frame_writer.cpp hit_geometry.cpp sequence.cpp)
# The per-pixel lanes: AVX2 where the build has it (top CMakeLists.txt, SKYRENDER_KERNEL_OPTIONS).
set_source_files_properties(hit_geometry.cpp PROPERTIES COMPILE_OPTIONS "${SKYRENDER_KERNEL_OPTIONS}")
target_link_libraries(sr_render PUBLIC sr_sky sr_scene sr_shade sr_output sr_raytrace sr_atmosphere sr_config TBB::tbb
                      PRIVATE skyrender_warnings)
