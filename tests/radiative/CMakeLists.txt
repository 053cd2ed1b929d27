# Tests of the spectral solver (sr_radiative). Its physics checks run at full table resolution
# (seconds each in Release, minutes under ASan): `heavy`, so the sanitizer suite leaves them to the
# Release suite; the solver's code runs under the sanitizers in tests/sky/reference (coarse tables),
# tests/shade (the lighting's sky irradiance) and the pipeline's reference renders.
# SKYRENDER_TEST_TABLE_DIR: the tests' shared table cache (tests/CMakeLists.txt): a solver whose
# tables another test of the suite computes too (the reference atmosphere at T = 3 and 10) is
# computed once and read by the others, except where the precomputation itself is under test.
set(_tables DEFINITIONS SKYRENDER_TEST_TABLE_DIR="${SKYRENDER_TEST_TABLE_DIR}")
skyrender_add_gtest(radiative_solver_test SOURCES solver_test.cpp LIBS sr_radiative LABELS heavy ${_tables})
# The refined-tables test precomputes about 20 times the default tables' work (~450 s of one core).
skyrender_add_gtest(radiative_convergence_test SOURCES convergence_test.cpp LIBS sr_radiative LABELS slow COST 460 ${_tables})
skyrender_add_gtest(radiative_monte_carlo_test SOURCES monte_carlo_test.cpp monte_carlo.cpp LIBS sr_radiative LABELS slow COST 125 ${_tables})
# The Earth's shadow (twilight) against the Monte Carlo: ~40 estimates of 150 000 paths.
skyrender_add_gtest(radiative_earth_shadow_test SOURCES earth_shadow_test.cpp monte_carlo.cpp LIBS sr_radiative LABELS slow COST 50 ${_tables})
