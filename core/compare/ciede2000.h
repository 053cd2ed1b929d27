#pragma once
// CIEDE2000 colour difference (CIE 142-2001), with kL = kC = kH = 1, as written out in
// G. Sharma, W. Wu, E. N. Dalal, "The CIEDE2000 color-difference formula: implementation notes,
// supplementary test data, and mathematical observations", Color Res. Appl. 30(1), 2005 — whose
// 34 test pairs are the unit test (tests/compare/ciede2000_test.cpp).
#include <cstddef>
#include <vector>

#include "core/compare/cielab.h"

namespace skyrender {

double ciede2000(const Lab& reference, const Lab& sample);

// Summary of per-pixel differences: mean, 95th percentile (the value at rank floor(0.95 (n-1))
// of the sorted differences) and maximum with its index.
struct DeltaEStats {
  double mean = 0.0, p95 = 0.0, max = 0.0;
  std::size_t max_index = 0;
};
DeltaEStats delta_e_stats(const std::vector<float>& per_pixel_de);

// CIEDE2000 of every pixel of two 8-bit sRGB buffers (3 bytes a pixel, same size), in parallel;
// the result does not depend on the thread count.
std::vector<float> ciede2000_srgb8(const std::vector<unsigned char>& a_rgb8, const std::vector<unsigned char>& b_rgb8);

}  // namespace skyrender
