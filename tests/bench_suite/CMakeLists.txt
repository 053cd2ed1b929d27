# Tests of `skyrender bench` (core/bench_suite).
skyrender_add_gtest(bench_suite_tests SOURCES suite_test.cpp metrics_test.cpp table_test.cpp run_test.cpp cli_bench_test.cpp
                    LIBS sr_bench_suite)
add_dependencies(bench_suite_tests skyrender)
