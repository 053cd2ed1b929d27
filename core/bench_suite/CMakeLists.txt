# sr_bench_suite: `skyrender bench` (docs/bench.md): the suite file, the error metrics, the CSV
# table and the runner (its error maps use core/compare/false_colour.h).
add_library(sr_bench_suite STATIC bench_suite.cpp error_metrics.cpp bench_table.cpp bench_runner.cpp)
target_link_libraries(sr_bench_suite PUBLIC sr_compare sr_render sr_sky sr_config sr_output sr_scene sr_raytrace sr_atmosphere sr_common TBB::tbb
                      PRIVATE skyrender_warnings)
