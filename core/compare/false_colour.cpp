#include "core/compare/false_colour.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace skyrender {
namespace {

struct RampStop {
  double de2000;
  SrgbColour colour;
};
constexpr std::array<RampStop, 6> kRamp = {{{0.0, {0.0f, 0.0f, 0.0f}},
                                            {1.0, {0.1f, 0.2f, 0.9f}},
                                            {2.0, {0.1f, 0.8f, 0.2f}},
                                            {5.0, {1.0f, 0.9f, 0.1f}},
                                            {10.0, {1.0f, 0.1f, 0.05f}},
                                            {20.0, {1.0f, 1.0f, 1.0f}}}};

}  // namespace

SrgbColour de2000_false_colour(double de) {
  if (!(de > kRamp.front().de2000)) return kRamp.front().colour;  // also NaN
  for (std::size_t i = 1; i < kRamp.size(); ++i) {
    if (de <= kRamp[i].de2000) {
      const float w = static_cast<float>((de - kRamp[i - 1].de2000) / (kRamp[i].de2000 - kRamp[i - 1].de2000));
      const SrgbColour& p = kRamp[i - 1].colour;
      const SrgbColour& q = kRamp[i].colour;
      return {p.r + w * (q.r - p.r), p.g + w * (q.g - p.g), p.b + w * (q.b - p.b)};
    }
  }
  return kRamp.back().colour;
}

void turbo_rgb8(double u, std::uint8_t out[3]) {
  const double x = std::clamp(u, 0.0, 1.0);
  const double x2 = x * x, x3 = x2 * x, x4 = x3 * x, x5 = x4 * x;
  const double r = 0.13572138 + 4.61539260 * x - 42.66032258 * x2 + 132.13108234 * x3 - 152.94239396 * x4 + 59.28637943 * x5;
  const double g = 0.09140261 + 2.19418839 * x + 4.84296658 * x2 - 14.18503333 * x3 + 4.27729857 * x4 + 2.82956604 * x5;
  const double b = 0.10667330 + 12.64194608 * x - 60.58204836 * x2 + 110.36276771 * x3 - 89.90310912 * x4 + 27.34824973 * x5;
  const double c[3] = {r, g, b};
  for (int i = 0; i < 3; ++i) out[i] = static_cast<std::uint8_t>(std::clamp(c[i], 0.0, 1.0) * 255.0 + 0.5);
}

std::vector<std::uint8_t> false_colour(const std::vector<float>& values, const FalseColourScale& s) {
  std::vector<std::uint8_t> rgb(values.size() * 3);
  const double span = s.log ? std::log10(s.hi / s.lo) : (s.hi - s.lo);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    std::uint8_t* o = &rgb[3 * i];
    if (!std::isfinite(v)) {
      o[0] = o[1] = o[2] = 128;
      continue;
    }
    const double u = s.log ? (v <= s.lo ? 0.0 : std::log10(v / s.lo) / span) : (v - s.lo) / span;
    turbo_rgb8(u, o);
  }
  return rgb;
}

}  // namespace skyrender
