# Tests of core/measured: the four real scans of data/measured-sky/ and every malformed file.
skyrender_add_gtest(measured_tests SOURCES measured_sky_test.cpp LIBS sr_measured sr_spectral)
