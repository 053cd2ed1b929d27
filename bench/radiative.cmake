# Speed of the reference solver (core/radiative, core/sky/reference): precomputation per turbidity, the 271-direction
# sky map, per-frame view table and per-pixel reads.
add_executable(radiative_bench ${CMAKE_CURRENT_LIST_DIR}/radiative_bench.cpp)
target_link_libraries(radiative_bench PRIVATE sr_sky_reference benchmark::benchmark_main skyrender_warnings)
