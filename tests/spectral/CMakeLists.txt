# Tests of core/spectral: the CIE observer, the photometric scale, Rec.709 colour, gamut mapping.
skyrender_add_gtest(spectral_tests SOURCES colour_test.cpp LIBS sr_spectral)
