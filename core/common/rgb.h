#pragma once
// Rgb: a linear Rec.709 / sRGB-primaries triple (D65 white).
//
// Every radiance that a model or the renderer passes around is an Rgb in *photometric* units: the
// linear sRGB of the spectral radiance's CIE XYZ, with XYZ as in docs/spec/reference-atmosphere.md
// (X = 683 * sum L xbar * 10 nm), so that luminance(rgb) is cd m^-2. Transmittances are Rgb too
// (dimensionless, per channel).
#include <cmath>

namespace skyrender {

struct Rgb {
  float r = 0.0f, g = 0.0f, b = 0.0f;

  constexpr Rgb() = default;
  constexpr Rgb(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}
  constexpr explicit Rgb(float v) : r(v), g(v), b(v) {}

  constexpr Rgb operator+(Rgb o) const { return {r + o.r, g + o.g, b + o.b}; }
  constexpr Rgb operator-(Rgb o) const { return {r - o.r, g - o.g, b - o.b}; }
  constexpr Rgb operator*(Rgb o) const { return {r * o.r, g * o.g, b * o.b}; }
  constexpr Rgb operator*(float s) const { return {r * s, g * s, b * s}; }
  constexpr Rgb operator/(float s) const { return {r / s, g / s, b / s}; }
  constexpr Rgb& operator+=(Rgb o) { r += o.r; g += o.g; b += o.b; return *this; }
  constexpr Rgb& operator*=(float s) { r *= s; g *= s; b *= s; return *this; }
  constexpr bool operator==(const Rgb&) const = default;
  constexpr float operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }
};

constexpr Rgb operator*(float s, Rgb c) { return c * s; }

// Luminance of linear Rec.709 (the Y row of the RGB -> XYZ matrix), cd m^-2 for our radiances.
constexpr float luminance(Rgb c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

inline bool is_finite(Rgb c) { return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b); }

}  // namespace skyrender
