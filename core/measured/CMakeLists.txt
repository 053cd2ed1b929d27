# Measured sky files (CSV: sun zenith, view directions, luminance, chromaticity, spectra) for the
# validation against real skies and `skyrender fit-atmosphere` (docs/spec/cli.md). Uses the value
# ranges of core/scene/limits.h (constants only) and the 48 wavelengths of core/spectral.
add_library(sr_measured STATIC measured_sky.cpp)
target_link_libraries(sr_measured PUBLIC sr_common sr_spectral PRIVATE skyrender_warnings)
