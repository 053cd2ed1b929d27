# fit-atmosphere: the reference solver's atmosphere fitted to measured skies with Ceres (sr_fit).
add_library(sr_fit STATIC atmosphere_fit.cpp)
target_link_libraries(sr_fit PUBLIC sr_measured sr_atmosphere PRIVATE sr_radiative sr_spectral sr_common Ceres::ceres TBB::tbb skyrender_warnings)
