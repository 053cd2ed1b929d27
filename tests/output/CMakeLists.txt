# Tests of core/output: the EXR writer and reader, atomic writes, fps.csv and run.json.
skyrender_add_gtest(output_tests SOURCES writers_test.cpp LIBS sr_output)
