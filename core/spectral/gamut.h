#pragma once
// Out-of-gamut colours (thesis 2.3.x): a Yxy outside the sRGB triangle has a negative linear-RGB
// channel. The thesis "reduces the saturation of the colour until it falls within the gamut";
// done here in closed form: c' = Y + k (c - Y) with Y the luminance and k in [0, 1] the largest
// value for which every channel is >= 0. The grey (Y, Y, Y) has luminance Y (the Rec.709
// luminance row sums to 1), so the luminance is kept exactly (to float rounding). There is no
// upper bound: the colours are HDR radiances.
#include <algorithm>

#include "core/common/rgb.h"

namespace skyrender {

inline Rgb desaturate_into_gamut(Rgb c) {
  const float Y = luminance(c);
  if (!(Y > 0.0f)) return Rgb{0.0f};
  float k = 1.0f;
  for (float v : {c.r, c.g, c.b})
    if (v < 0.0f) k = std::min(k, Y / (Y - v));
  if (k >= 1.0f) return c;
  const Rgb out{Y + k * (c.r - Y), Y + k * (c.g - Y), Y + k * (c.b - Y)};
  return {std::max(0.0f, out.r), std::max(0.0f, out.g), std::max(0.0f, out.b)};  // rounding
}

}  // namespace skyrender
