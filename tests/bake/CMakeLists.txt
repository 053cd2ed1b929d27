# Tests of the offline bake (core/bake): the Ceres Perez fit, the bake of small synthetic grids,
# and the bake and info commands (cli/commands/bake.cpp, info.cpp, compiled here too so that they
# are tested without the CLI11 front end).
set(_bake_commands ${PROJECT_SOURCE_DIR}/cli/commands/bake.cpp ${PROJECT_SOURCE_DIR}/cli/commands/info.cpp
                   ${PROJECT_SOURCE_DIR}/cli/run_command.cpp)
skyrender_add_gtest(bake_tests
  SOURCES perez_fit_test.cpp bake_test.cpp commands_test.cpp ${_bake_commands}
  LIBS sr_bake sr_sky)
add_executable(thesis_bake_tool bake_tool.cpp ${_bake_commands})
target_link_libraries(thesis_bake_tool PRIVATE sr_bake sr_sky skyrender_warnings)
