# `precomputed` (sr_sky_precomputed): the reference solver's rays tabulated once per atmosphere in
# Bruneton's parametrisation and read per pixel (docs/precomputed-model.md).
add_library(sr_sky_precomputed STATIC precomputed_tables.cpp precomputed_model.cpp pixel_lanes.cpp)
# The per-pixel kernel on eight lanes where the build has AVX2 (core/common/float_lanes.h).
set_source_files_properties(pixel_lanes.cpp PROPERTIES COMPILE_OPTIONS "${SKYRENDER_KERNEL_OPTIONS}")
target_link_libraries(sr_sky_precomputed PUBLIC sr_radiative sr_atmosphere sr_spectral sr_common PRIVATE TBB::tbb skyrender_warnings)
skyrender_clears_test_model_cache(sr_sky_precomputed)  # its code decides the tables' values
