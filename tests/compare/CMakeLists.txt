# Tests of core/compare: CIELAB, CIEDE2000 against Sharma et al.'s published pairs, the ramps.
skyrender_add_gtest(compare_tests SOURCES ciede2000_test.cpp LIBS sr_compare)
