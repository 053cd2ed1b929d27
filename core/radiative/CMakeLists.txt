# The spectral multiple-scattering solver of the reference atmosphere (sr_radiative); the model
# that answers with it is core/sky/reference/.
add_library(sr_radiative STATIC scattering_tables.cpp ray_integrator.cpp multiple_scattering.cpp table_cache.cpp
                                reference_solver.cpp rgb_collapse.cpp view_table.cpp)
target_link_libraries(sr_radiative PUBLIC sr_atmosphere sr_spectral sr_common TBB::tbb glm::glm PRIVATE skyrender_warnings)
# Floating-point traps are never enabled in skyrender; without -fno-trapping-math GCC will not
# if-convert the clamps of the 48-wide spectral loops (exp_neg), so they would not vectorise.
target_compile_options(sr_radiative PRIVATE -fno-trapping-math)
skyrender_clears_test_model_cache(sr_radiative)  # its code decides the tables' values
