# Per-call cost of each analytic model's sky_radiance and segment (core/sky/analytic).
add_executable(models_bench ${CMAKE_CURRENT_LIST_DIR}/models_bench.cpp)
target_link_libraries(models_bench PRIVATE sr_sky benchmark::benchmark_main skyrender_warnings)
