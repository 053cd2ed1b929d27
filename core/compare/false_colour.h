#pragma once
// False-colour maps of per-pixel errors, the two ramps of the project in one place:
// * de2000_false_colour: CIEDE2000 differences (`skyrender diff --out`, golden-frame reports) on
//   fixed stops with a meaning: black (0) -> blue (1, about the threshold of perception) -> green
//   (2) -> yellow (5) -> red (10) -> white (20 and beyond);
// * false_colour: any other error (the bench's error-map PNGs): a value v maps to the
// Turbo colour map (Mikhailov 2019, its published polynomial fit) at position
//   u = clamp(log10(v / lo) / log10(hi / lo), 0, 1)   (log scale; values <= lo are the map's start)
// or u = clamp((v - lo) / (hi - lo), 0, 1) (linear). Undefined values (NaN) are mid grey.
#include <cstdint>
#include <vector>

namespace skyrender {

struct SrgbColour {
  float r, g, b;  // sRGB-encoded, [0, 1]
};
// The CIEDE2000 ramp, linear between its stops; NaN and values <= 0 are black.
SrgbColour de2000_false_colour(double de2000);

struct FalseColourScale {
  double lo = 1e-3, hi = 1.0;
  bool log = true;
};

// RGB8 of u in [0, 1] on the Turbo map.
void turbo_rgb8(double u, std::uint8_t out[3]);

std::vector<std::uint8_t> false_colour(const std::vector<float>& values, const FalseColourScale& scale);

}  // namespace skyrender
