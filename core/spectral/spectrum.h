#pragma once
// Spectrum: a spectral quantity sampled at the 48 wavelengths of the reference atmosphere,
// lambda_i = 360 + 10 i nm, i = 0..47 (docs/spec/reference-atmosphere.md, "Spectrum"). Point samples, not
// bins. Units are those of the quantity (radiance W m^-2 sr^-1 nm^-1, an optical depth, ...).
#include <array>
#include <cmath>
#include <cstddef>

namespace skyrender {

inline constexpr std::size_t kSpectrumSamples = 48;
inline constexpr double kLambdaMin_nm = 360.0;
inline constexpr double kLambdaStep_nm = 10.0;

constexpr double wavelength_nm(std::size_t i) { return kLambdaMin_nm + kLambdaStep_nm * static_cast<double>(i); }

struct Spectrum {
  std::array<double, kSpectrumSamples> v{};

  constexpr Spectrum() = default;
  constexpr explicit Spectrum(double c) { v.fill(c); }

  constexpr double& operator[](std::size_t i) { return v[i]; }
  constexpr double operator[](std::size_t i) const { return v[i]; }
  static constexpr std::size_t size() { return kSpectrumSamples; }

#define SKYRENDER_SPECTRUM_OP(op)                                                   \
  constexpr Spectrum& operator op##=(const Spectrum& o) {                            \
    for (std::size_t i = 0; i < kSpectrumSamples; ++i) v[i] op## = o.v[i];           \
    return *this;                                                                    \
  }                                                                                  \
  constexpr Spectrum& operator op##=(double s) {                                     \
    for (std::size_t i = 0; i < kSpectrumSamples; ++i) v[i] op## = s;                \
    return *this;                                                                    \
  }                                                                                  \
  friend constexpr Spectrum operator op(Spectrum a, const Spectrum& b) { return a op## = b; } \
  friend constexpr Spectrum operator op(Spectrum a, double s) { return a op## = s; }
  SKYRENDER_SPECTRUM_OP(+)
  SKYRENDER_SPECTRUM_OP(-)
  SKYRENDER_SPECTRUM_OP(*)
  SKYRENDER_SPECTRUM_OP(/)
#undef SKYRENDER_SPECTRUM_OP
  friend constexpr Spectrum operator*(double s, Spectrum a) { return a *= s; }
  constexpr bool operator==(const Spectrum&) const = default;
};

inline Spectrum exp(const Spectrum& s) {
  Spectrum r;
  for (std::size_t i = 0; i < kSpectrumSamples; ++i) r[i] = std::exp(s[i]);
  return r;
}

}  // namespace skyrender
