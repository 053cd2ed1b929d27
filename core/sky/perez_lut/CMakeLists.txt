# `thesis` (sr_perez_lut): the seed thesis's model at run time. Read top-down: perez.h ->
# perez_feasibility.h -> sky_directions.h -> lut.h / lut_file.h -> altitude_interpolation.h,
# sky_texture.h, musgrave_transparency.h, segment_extinction.h -> thesis_model.h. The LUT is
# made offline by core/bake/.
add_library(sr_perez_lut STATIC
  perez_feasibility.cpp
  sky_directions.cpp
  lut_file.cpp
  altitude_interpolation.cpp
  thesis_model.cpp
)
# The thesis model's batch kernels: AVX2 where the build has it (top CMakeLists.txt, SKYRENDER_AVX2).
set_source_files_properties(thesis_model.cpp PROPERTIES COMPILE_OPTIONS "${SKYRENDER_KERNEL_OPTIONS}")
target_link_libraries(sr_perez_lut PUBLIC sr_atmosphere sr_spectral sr_common glm::glm PRIVATE TBB::tbb skyrender_warnings)
