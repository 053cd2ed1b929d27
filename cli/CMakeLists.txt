# The executable. CLI11 is heavy to compile (about 8 s a file), so it lives in main.cpp alone; each
# command's work is a plain function in cli/commands/<command>.cpp.
file(GLOB _command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(skyrender main.cpp run_command.cpp ${_command_sources})
target_link_libraries(skyrender PRIVATE CLI11::CLI11 skyrender_warnings sr_render sr_sky sr_bake sr_bench_suite sr_compare
                      sr_fit sr_measured sr_config sr_output sr_common)
set_target_properties(skyrender PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
