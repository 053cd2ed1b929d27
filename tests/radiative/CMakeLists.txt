# Tests of the spectral solver (sr_radiative). Its physics checks run at full table resolution
# (seconds each in Release, minutes under ASan): `heavy`, so the sanitizer suite leaves them to the
# Release suite; the solver's code runs under the sanitizers in tests/sky/reference (coarse tables),
# tests/shade (the lighting's sky irradiance) and the pipeline's reference renders.
skyrender_add_gtest(radiative_solver_test SOURCES solver_test.cpp LIBS sr_radiative LABELS heavy)
# The refined-tables test precomputes ~9 times the default tables (~150 s of CPU): 600 s leaves room
# for a loaded 2-core machine.
skyrender_add_gtest(radiative_convergence_test SOURCES convergence_test.cpp LIBS sr_radiative LABELS slow TIMEOUT 600 COST 280)
skyrender_add_gtest(radiative_monte_carlo_test SOURCES monte_carlo_test.cpp monte_carlo.cpp LIBS sr_radiative LABELS slow TIMEOUT 300 COST 60)
# The Earth's shadow (twilight) against the Monte Carlo: ~40 estimates of 150 000 paths.
skyrender_add_gtest(radiative_earth_shadow_test SOURCES earth_shadow_test.cpp monte_carlo.cpp LIBS sr_radiative LABELS slow TIMEOUT 600 COST 35)
