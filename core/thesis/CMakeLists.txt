# The thesis model (sr_thesis): Perez fits (Ceres), the LUT file, the bake, the `thesis` model.
# Read top-down: perez.h -> perez_fit.h -> sky_directions.h -> lut.h / lut_file.h -> bake.h ->
# altitude_interpolation.h, sky_texture.h, musgrave_transparency.h -> thesis_model.h.
add_library(sr_thesis STATIC
  perez_fit.cpp
  sky_directions.cpp
  lut_file.cpp
  synthetic_sky_model.cpp
  bake_config.cpp
  bake.cpp
  altitude_interpolation.cpp
  thesis_model.cpp
)
# The thesis model's batch kernels: AVX2 where the build has it (top CMakeLists.txt, SKYRENDER_AVX2).
set_source_files_properties(thesis_model.cpp PROPERTIES COMPILE_OPTIONS "${SKYRENDER_KERNEL_OPTIONS}")
target_link_libraries(sr_thesis
  PUBLIC sr_spectral sr_common glm::glm
  PRIVATE Ceres::ceres yaml-cpp TBB::tbb skyrender_warnings)
# The reference solver is the real sky source of the bake; wired in when it exists.
if(TARGET sr_radiative AND EXISTS ${PROJECT_SOURCE_DIR}/core/radiative/reference_solver.h)
  target_sources(sr_thesis PRIVATE reference_sky_source.cpp)
  target_link_libraries(sr_thesis PUBLIC sr_radiative)
  target_compile_definitions(sr_thesis PUBLIC SKYRENDER_HAVE_REFERENCE_MODEL=1)
endif()
# The default bake config is built in, so that `skyrender bake` without --config works anywhere.
file(READ ${PROJECT_SOURCE_DIR}/configs/lut/default.yaml _default_bake_yaml)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/default_bake_config.inc
     CONTENT "// Generated from configs/lut/default.yaml by core/thesis/CMakeLists.txt. Do not edit.\nR\"skyrender_yaml(${_default_bake_yaml})skyrender_yaml\"\n"
     @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/lut/default.yaml)
target_include_directories(sr_thesis PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
