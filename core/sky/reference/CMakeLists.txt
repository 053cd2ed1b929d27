# `reference` (sr_sky_reference): the spectral solver of core/radiative/ as an AtmosphereModel.
add_library(sr_sky_reference STATIC reference_model.cpp)
target_link_libraries(sr_sky_reference PUBLIC sr_radiative sr_atmosphere sr_spectral sr_common PRIVATE TBB::tbb skyrender_warnings)
