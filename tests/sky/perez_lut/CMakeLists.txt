# Tests of the thesis model at run time (core/sky/perez_lut). Their small LUTs are baked from a
# synthetic Perez sky with core/bake (test_lut.h).
skyrender_add_gtest(sky_perez_lut_tests
  SOURCES lut_file_test.cpp transparency_test.cpp altitude_interpolation_test.cpp thesis_model_test.cpp
  LIBS sr_perez_lut sr_bake)
# Against the reference solver: slow (its tables take ~20 s of CPU per turbidity, shared with the
# other tests through their model cache; the fresh bake of two turbidities, uncached as every bake,
# ~45 s of CPU).
skyrender_add_gtest(sky_perez_lut_reference_tests
  SOURCES reference_comparison_test.cpp
  LIBS sr_perez_lut sr_bake
  DEFINITIONS SKYRENDER_TEST_TABLE_DIR="${SKYRENDER_TEST_TABLE_DIR}"
  LABELS slow
  TIMEOUT 900
  COST 130)
