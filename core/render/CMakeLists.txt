add_library(sr_render STATIC frame_cast.cpp frame_plan.cpp frame_renderer.cpp frame_writer.cpp sequence.cpp)
target_link_libraries(sr_render PUBLIC sr_sky sr_scene sr_shade sr_output sr_raytrace sr_atmosphere sr_config TBB::tbb
                      PRIVATE skyrender_warnings)
