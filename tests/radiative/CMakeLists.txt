# Tests of the spectral solver (sr_radiative).
skyrender_add_gtest(radiative_solver_test SOURCES solver_test.cpp LIBS sr_radiative)
# The refined-tables test precomputes ~9 times the default tables (~150 s of CPU): 600 s leaves room
# for a loaded 2-core machine.
skyrender_add_gtest(radiative_convergence_test SOURCES convergence_test.cpp LIBS sr_radiative LABELS slow TIMEOUT 600)
skyrender_add_gtest(radiative_monte_carlo_test SOURCES monte_carlo_test.cpp monte_carlo.cpp LIBS sr_radiative LABELS slow TIMEOUT 300)
