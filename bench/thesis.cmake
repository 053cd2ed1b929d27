# The thesis model (core/sky/perez_lut, core/bake): LUT load, sky-map rebuild, per-pixel sky and segment, one cell's bake.
add_executable(thesis_bench ${CMAKE_CURRENT_LIST_DIR}/thesis_bench.cpp)
target_link_libraries(thesis_bench PRIVATE sr_sky sr_bake benchmark::benchmark_main skyrender_warnings)
target_compile_definitions(thesis_bench PRIVATE SKYRENDER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Where one chain of the bake spends its CPU (precomputation, sky maps, fits), per turbidity.
if(TARGET sr_radiative)
  add_executable(bake_phases ${CMAKE_CURRENT_LIST_DIR}/bake_phases.cpp)
  target_link_libraries(bake_phases PRIVATE sr_bake skyrender_warnings)
endif()
