// libFuzzer target: the measured sky file reader (core/measured/measured_sky.h) on arbitrary text.
// Only InputError is an acceptable failure, and a file that reads must hold what the reader
// promises: at least one sample, each with a view zenith in 0..90, an azimuth in -360..720, a
// finite positive Y, a sun distance in 0..180, and x, y and the spectrum exactly when the file
// has them.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/common/error.h"
#include "core/measured/measured_sky.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const skyrender::MeasuredSky sky = skyrender::parse_measured_sky(text, "fuzz.csv");
    if (sky.samples.empty() || !(sky.sun_zenith_deg >= 0.0 && sky.sun_zenith_deg <= 120.0)) __builtin_trap();
    for (const skyrender::MeasuredSample& s : sky.samples) {
      if (!(s.view_zenith_deg >= 0.0 && s.view_zenith_deg <= 90.0)) __builtin_trap();
      if (!(s.view_azimuth_deg >= -360.0 && s.view_azimuth_deg <= 720.0)) __builtin_trap();
      if (!(std::isfinite(s.Y_cd_m2) && s.Y_cd_m2 > 0.0)) __builtin_trap();
      if (!(s.sun_distance_deg >= 0.0 && s.sun_distance_deg <= 180.0)) __builtin_trap();
      if (s.xy.has_value() != sky.has_chromaticity || s.radiance.has_value() != sky.has_spectrum) __builtin_trap();
      if (s.radiance)
        for (double v : s.radiance->v)
          if (!(std::isfinite(v) && v >= 0.0)) __builtin_trap();
    }
    (void)skyrender::without_sun_neighbourhood(sky, 10.0);
  } catch (const skyrender::InputError&) {
  }
  return 0;
}
