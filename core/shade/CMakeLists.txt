add_library(sr_shade STATIC lighting.cpp reference_lighting.cpp)
target_link_libraries(sr_shade PUBLIC sr_spectral sr_common glm::glm PRIVATE sr_atmosphere sr_radiative TBB::tbb skyrender_warnings)
