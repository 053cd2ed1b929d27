#pragma once
// The display table's look-up (display_encoder.h) on eight lanes: AVX2 builds only (this file's
// source gets SKYRENDER_KERNEL_OPTIONS). The same float operations in the same order as the
// per-pixel look-up of display_encoder.cpp, so the same bytes: the shaper, the cell's flag, the
// tetrahedral blend with its tie-breaking, the output shaper's code. Lanes the table does not
// answer (outside its domain, not finite, or in a cell that takes the exact path) are left to the
// caller, which takes them one at a time. Why: the per-pixel look-up took 20-23 ms of CPU a
// 1280x720 frame, a third of the frame's writing (docs/performance.md, "Writing").
#include <cstdint>

#include "core/common/rgb.h"

namespace skyrender {

// What the look-up reads, owned by the encoder.
struct DisplayTableView {
  const float* table = nullptr;             // [N][N][N][4]: shaped outputs at the nodes (R, G, B, 0)
  const std::uint8_t* exact_cell = nullptr; // [(N-1)^3], then 3 bytes of padding: 1 = the exact path
  const std::uint8_t* codes = nullptr;      // [65536]: shaped value (65535 steps) -> code
  std::uint32_t shaper_b0 = 0;              // the shaper's u(x) = (bits(x + offset) - b0) * to_u
  float shaper_offset = 0.0f, shaper_to_u = 0.0f;
  int size = 0;                             // N
  float domain_max = 0.0f;                  // the domain per channel: [0, domain_max]
};

// Whether this build has the eight-lane look-up.
bool display_table_lanes_available();

// Pixels px[0..7] scaled by `scale`: their codes (R, G, B bytes each) into out[0..23] where the
// table answers; returns the mask of the lanes it did not write (bit i: pixel i). Without AVX2:
// writes nothing and returns 0xFF.
std::uint32_t display_table_lookup8(const DisplayTableView& t, const Rgb* px, float scale, std::uint8_t* out);

}  // namespace skyrender
