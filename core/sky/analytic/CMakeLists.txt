# The analytic baseline models (sr_sky_analytic). Each model is one header (its factory) and one
# source file; the conventions they share are one file each: rgb_wavelengths (the three RGB
# wavelengths and radiometric -> Rgb), phase_functions, scattering_coefficients (Preetham's beta_R
# and beta_M), preetham_sunlight (Preetham's Appendix 1 sun), spherical_optical_length.
add_library(sr_sky_analytic STATIC
  rgb_wavelengths.cpp
  scattering_coefficients.cpp
  preetham_sunlight.cpp
  hoffman_preetham_model.cpp
  preetham_sky.cpp
  preetham_model.cpp
  spherical_optical_length.cpp
  nielsen_model.cpp
)
target_link_libraries(sr_sky_analytic PUBLIC sr_spectral sr_common glm::glm PRIVATE skyrender_warnings)
# The per-pixel batch kernels: AVX2 where the build has it (top CMakeLists.txt, SKYRENDER_AVX2).
target_compile_options(sr_sky_analytic PRIVATE ${SKYRENDER_KERNEL_OPTIONS})
target_compile_definitions(sr_sky_analytic PUBLIC $<$<BOOL:${SKYRENDER_AVX2}>:SKYRENDER_KERNELS_AVX2=1>)
