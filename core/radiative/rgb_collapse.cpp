#include "core/radiative/rgb_collapse.h"

#include <algorithm>

#include "core/common/float4.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

RgbWeights make_weights() {
  const Spectrum& sun = solar_irradiance_W_m2_nm();
  const Rgb white = spectrum_to_rgb(sun);
  RgbWeights w{};
  for (std::size_t i = 0; i < kSpectrumSamples; ++i) {
    Spectrum one(0.0), sun_i(0.0);
    one[i] = 1.0;
    sun_i[i] = sun[i];
    const Rgb c = spectrum_to_rgb(one), s = spectrum_to_rgb(sun_i);
    w.radiance[0][i] = c.r, w.radiance[1][i] = c.g, w.radiance[2][i] = c.b;
    w.transmittance[0][i] = s.r / white.r, w.transmittance[1][i] = s.g / white.g, w.transmittance[2][i] = s.b / white.b;
  }
  return w;
}

// Four partial sums per channel (Float4 lanes: SSE2 on every x86-64), added in a fixed order at
// the end: a single running sum would not vectorise without reassociation, and written by hand
// the bits do not depend on the ISA the function is compiled for.
Rgb dot(const std::array<std::array<float, kSpectrumSamples>, 3>& w, const FloatSpectrum& s) {
  static_assert(kSpectrumSamples % 4 == 0);
  Float4 acc[3] = {Float4(0.0f), Float4(0.0f), Float4(0.0f)};
  for (std::size_t i = 0; i < kSpectrumSamples; i += 4) {
    const Float4 x = Float4::load(&s.v[i]);
    for (int k = 0; k < 3; ++k) acc[k] = acc[k] + Float4::load(&w[k][i]) * x;
  }
  float c[3];
  for (int k = 0; k < 3; ++k) c[k] = (acc[k].lane(0) + acc[k].lane(1)) + (acc[k].lane(2) + acc[k].lane(3));
  return {c[0], c[1], c[2]};
}

}  // namespace

const RgbWeights& rgb_weights() {
  static const RgbWeights w = make_weights();
  return w;
}

Rgb rgb_transmittance(const Spectrum& transmittance) {
  static const Rgb white = spectrum_to_rgb(solar_irradiance_W_m2_nm());
  const Rgb c = spectrum_to_rgb(transmittance * solar_irradiance_W_m2_nm());
  return {std::clamp(c.r / white.r, 0.0f, 1.0f), std::clamp(c.g / white.g, 0.0f, 1.0f), std::clamp(c.b / white.b, 0.0f, 1.0f)};
}

Rgb rgb_radiance_f(const FloatSpectrum& radiance) { return dot(rgb_weights().radiance, radiance); }

Rgb rgb_transmittance_f(const FloatSpectrum& transmittance) {
  // Divided by the same dot product of a transmittance of 1, so that T = 1 gives exactly 1 (the
  // float weights' sum is 1 only to rounding): a segment of length 0 keeps all the light, and a
  // longer one no more than it.
  static const Rgb white = dot(rgb_weights().transmittance, FloatSpectrum(1.0f));
  const Rgb d = dot(rgb_weights().transmittance, transmittance);
  const Rgb c{d.r / white.r, d.g / white.g, d.b / white.b};
  return {std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f), std::clamp(c.b, 0.0f, 1.0f)};
}

}  // namespace skyrender
