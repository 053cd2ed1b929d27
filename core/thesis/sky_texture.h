#pragma once
// The observer's sky map as a texture over (remapped zenith theta' in [0, 90] deg, azimuth from
// the sun phi in [0, 180] deg), texels at the nodes, bilinear lookup: O(1) per pixel where the
// thesis scanned its 271 endpoints with a line test per pixel. The sky of a horizontally uniform
// atmosphere is symmetric about the sun's vertical plane, so phi in (180, 360) reads phi' = 360 - phi.
// theta' puts the observer's geometric horizon at the last row (perez.h), so the rows resolve
// the bright band just above it at every altitude.
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/vec3.hpp>

#include "core/common/earth.h"
#include "core/common/rgb.h"

namespace skyrender {

class SkyTexture {
 public:
  static constexpr int kRows = 64;    // theta' 0 .. 90 deg, 1.43 deg apart
  static constexpr int kCols = 128;   // phi 0 .. 180 deg, 1.42 deg apart

  SkyTexture() : texels_(static_cast<std::size_t>(kRows) * kCols) {}

  static double row_remapped_zenith_rad(int row) { return 0.5 * earth::kPi * row / (kRows - 1); }
  static double col_azimuth_rad(int col) { return earth::kPi * col / (kCols - 1); }

  Rgb& at(int row, int col) { return texels_[static_cast<std::size_t>(row) * kCols + col]; }
  const Rgb& at(int row, int col) const { return texels_[static_cast<std::size_t>(row) * kCols + col]; }

  // Bilinear lookup at theta' (clamped to [0, pi/2]: below the geometric horizon, the horizon's
  // colour) and phi = |azimuth from the sun|.
  Rgb lookup(double remapped_zenith_rad, double abs_azimuth_rad) const {
    // Written so that a NaN lands on texel 0 (std::clamp would pass it on to the int conversion).
    const auto unit = [](double t) { return t > 0.0 ? (t < 1.0 ? t : 1.0) : 0.0; };
    // Multiplications by the reciprocals, not divisions: this runs for every pixel.
    constexpr double kInvHalfPi = 2.0 / earth::kPi, kInvPi = 1.0 / earth::kPi;
    const double u = unit(remapped_zenith_rad * kInvHalfPi) * (kRows - 1);
    const double v = unit(abs_azimuth_rad * kInvPi) * (kCols - 1);
    const int r0 = std::min(static_cast<int>(u), kRows - 2), c0 = std::min(static_cast<int>(v), kCols - 2);
    const float fu = static_cast<float>(u - r0), fv = static_cast<float>(v - c0);
    const Rgb top = at(r0, c0) * (1.0f - fv) + at(r0, c0 + 1) * fv;
    const Rgb bottom = at(r0 + 1, c0) * (1.0f - fv) + at(r0 + 1, c0 + 1) * fv;
    return top * (1.0f - fu) + bottom * fu;
  }

 private:
  std::vector<Rgb> texels_;
};

}  // namespace skyrender
