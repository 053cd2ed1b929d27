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
#include "core/common/float_lanes.h"
#include "core/common/rgb.h"

namespace skyrender {

class SkyTexture {
 public:
  static constexpr int kRows = 64;    // theta' 0 .. 90 deg, 1.43 deg apart
  static constexpr int kCols = 128;   // phi 0 .. 180 deg, 1.42 deg apart

  SkyTexture() : texels_(static_cast<std::size_t>(kRows) * kCols) {}

  // FloatV::kLanes lookups at once (the renderer's batch path, four or eight lanes), the same
  // rule in float, written to r[k], g[k], b[k] for lane k. Neighbouring pixels of a tile are
  // 0.06 deg apart and a texel 1.4 deg wide, so most vectors of lanes fall in one or two cells:
  // then each cell's four texels are read once and each channel is blended on all lanes at once.
  // Otherwise each lane's four texels are read as four-float vectors (a texel is padded to 16 bytes for
  // that), blended, and turned back into channel vectors four lanes at a time. Both do, per lane
  // and channel, the same operations in the same order: (t00 (1 - fv) + t01 fv) (1 - fu) +
  // (t10 (1 - fv) + t11 fv) fu, so which one ran does not change a bit.
  template <FloatVector V>
  void lookup(V remapped_zenith_rad, V abs_azimuth_rad, float* r, float* g, float* b) const {
    // max(min(t, 1), 0), in the order that sends a NaN t to 0 (SSE's min/max return the second operand).
    const auto unit = [](V t) { return max(min(t, V(1.0f)), V(0.0f)); };
    const V u = unit(remapped_zenith_rad * V(static_cast<float>(2.0 / kPi))) * V(kRows - 1.0f);
    const V v = unit(abs_azimuth_rad * V(static_cast<float>(1.0 / kPi))) * V(kCols - 1.0f);
    // min(trunc(u), kRows - 2) == trunc(min(u, kRows - 2)) for u >= 0.
    const V r0 = truncate(min(u, V(kRows - 2.0f))), c0 = truncate(min(v, V(kCols - 2.0f)));
    const V cell = r0 * V(static_cast<float>(kCols)) + c0;  // exact: integers below 2^24
    const V fu = u - r0, fv = v - c0;
    // The vector's lanes usually lie in one cell, or in two (a run of pixels crossing a texel
    // boundary): each such cell is blended on all lanes and each lane takes its own cell's answer.
    const float first = cell.lane(0), last = cell.lane(V::kLanes - 1);
    const V in_first = cell == V(first);
    if (all(in_first | (cell == V(last)))) {
      const V wv1 = V(1.0f) - fv, wu1 = V(1.0f) - fu;
      const auto blend = [&](float cell_index, int channel) {
        const Texel* t = &texels_[static_cast<std::size_t>(static_cast<int>(cell_index))];
        const auto texel = [&](int offset) { return V((&t[offset].colour.r)[channel]); };
        const V top = texel(0) * wv1 + texel(1) * fv, bottom = texel(kCols) * wv1 + texel(kCols + 1) * fv;
        return top * wu1 + bottom * fu;
      };
      const bool one_cell = all(in_first);
      float* out[3] = {r, g, b};
      for (int c = 0; c < 3; ++c) {
        const V a = blend(first, c);
        (one_cell ? a : select(in_first, a, blend(last, c))).store(out[c]);
      }
      return;
    }
    alignas(32) float index[V::kLanes], fu_lane[V::kLanes], fv_lane[V::kLanes];
    cell.store(index), fu.store(fu_lane), fv.store(fv_lane);
    for (int q = 0; q < V::kLanes; q += 4) {
      Float4 c[4];
      for (int k = 0; k < 4; ++k) {
        const int lane = q + k;
        const Texel* t = &texels_[static_cast<std::size_t>(static_cast<int>(index[lane]))];
        const Float4 wv(fv_lane[lane]), wv1(1.0f - fv_lane[lane]), wu(fu_lane[lane]), wu1(1.0f - fu_lane[lane]);
        const Float4 top = Float4::load(&t[0].colour.r) * wv1 + Float4::load(&t[1].colour.r) * wv;
        const Float4 bottom = Float4::load(&t[kCols].colour.r) * wv1 + Float4::load(&t[kCols + 1].colour.r) * wv;
        c[k] = top * wu1 + bottom * wu;
      }
      transpose(c[0], c[1], c[2], c[3]);
      c[0].store(r + q), c[1].store(g + q), c[2].store(b + q);
    }
  }

  static double row_remapped_zenith_rad(int row) { return 0.5 * kPi * row / (kRows - 1); }
  static double col_azimuth_rad(int col) { return kPi * col / (kCols - 1); }

  Rgb& at(int row, int col) { return texels_[static_cast<std::size_t>(row) * kCols + col].colour; }
  const Rgb& at(int row, int col) const { return texels_[static_cast<std::size_t>(row) * kCols + col].colour; }

  // Bilinear lookup at theta' (clamped to [0, pi/2]: below the geometric horizon, the horizon's
  // colour) and phi = |azimuth from the sun|.
  Rgb lookup(double remapped_zenith_rad, double abs_azimuth_rad) const {
    // Written so that a NaN lands on texel 0 (std::clamp would pass it on to the int conversion).
    const auto unit = [](double t) { return t > 0.0 ? (t < 1.0 ? t : 1.0) : 0.0; };
    // Multiplications by the reciprocals, not divisions: this runs for every pixel.
    constexpr double kInvHalfPi = 2.0 / kPi, kInvPi = 1.0 / kPi;
    const double u = unit(remapped_zenith_rad * kInvHalfPi) * (kRows - 1);
    const double v = unit(abs_azimuth_rad * kInvPi) * (kCols - 1);
    const int r0 = std::min(static_cast<int>(u), kRows - 2), c0 = std::min(static_cast<int>(v), kCols - 2);
    const float fu = static_cast<float>(u - r0), fv = static_cast<float>(v - c0);
    const Rgb top = at(r0, c0) * (1.0f - fv) + at(r0, c0 + 1) * fv;
    const Rgb bottom = at(r0 + 1, c0) * (1.0f - fv) + at(r0 + 1, c0 + 1) * fv;
    return top * (1.0f - fu) + bottom * fu;
  }

 private:
  // A texel padded to four floats, so that the batch lookup reads it as one vector.
  struct alignas(16) Texel {
    Rgb colour;
    float unused = 0.0f;
  };
  static_assert(sizeof(Texel) == 16);
  std::vector<Texel> texels_;
};

}  // namespace skyrender
