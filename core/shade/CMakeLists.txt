add_library(sr_shade STATIC lighting.cpp lighting_lanes.cpp reference_lighting.cpp)
# The per-pixel lanes: AVX2 where the build has it (top CMakeLists.txt, SKYRENDER_KERNEL_OPTIONS).
set_source_files_properties(lighting_lanes.cpp PROPERTIES COMPILE_OPTIONS "${SKYRENDER_KERNEL_OPTIONS}")
target_link_libraries(sr_shade PUBLIC sr_spectral sr_common glm::glm PRIVATE sr_atmosphere sr_radiative TBB::tbb skyrender_warnings)
