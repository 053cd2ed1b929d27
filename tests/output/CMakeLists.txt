# Tests of core/output: the EXR and PNG writers and reader, the display encoder's table, atomic
# writes, fps.csv and run.json; the deflate encoder (inflated by libdeflate).
skyrender_add_gtest(output_tests SOURCES writers_test.cpp display_encoder_test.cpp deflate_encoder_test.cpp LIBS sr_output PkgConfig::LIBDEFLATE)
