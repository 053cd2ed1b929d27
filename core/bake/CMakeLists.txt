# The offline bake of the thesis LUT (sr_bake): the grid config, one reference-solver sky map per
# cell (or a synthetic Perez sky for tests), one Ceres Perez fit per map, the LUT written.
add_library(sr_bake STATIC
  perez_fit.cpp
  synthetic_sky_model.cpp
  reference_sky_source.cpp
  bake_config.cpp
  bake.cpp
)
target_link_libraries(sr_bake
  PUBLIC sr_perez_lut sr_radiative sr_atmosphere sr_spectral sr_common glm::glm
  PRIVATE Ceres::ceres yaml-cpp TBB::tbb skyrender_warnings)
# The default bake config is built in, so that `skyrender bake` without --config works anywhere.
file(READ ${PROJECT_SOURCE_DIR}/configs/lut/default.yaml _default_bake_yaml)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/default_bake_config.inc
     CONTENT "// Generated from configs/lut/default.yaml by core/bake/CMakeLists.txt. Do not edit.\nR\"skyrender_yaml(${_default_bake_yaml})skyrender_yaml\"\n"
     @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/lut/default.yaml)
target_include_directories(sr_bake PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
