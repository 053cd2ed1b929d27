# The reference atmosphere: density profiles, spectral coefficients, optical depth (sr_atmosphere).
add_library(sr_atmosphere STATIC molecular_density.cpp optical_column_table.cpp aerosol_amount.cpp aerosol_presets.cpp atmosphere_keys.cpp atmosphere.cpp)
target_link_libraries(sr_atmosphere PUBLIC sr_spectral sr_common TBB::tbb PRIVATE skyrender_warnings)
skyrender_clears_test_model_cache(sr_atmosphere)  # its code decides the tables' values
