# Tests of the shared lighting (core/shade).
skyrender_add_gtest(shade_tests SOURCES lighting_test.cpp LIBS sr_shade sr_atmosphere)
