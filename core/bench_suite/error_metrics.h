#pragma once
// The per-pixel errors of a frame against the truth frame, and their statistics over the sky, the
// terrain and all pixels (docs/bench.md, "Error metrics"):
//   * relative luminance error |Y - Y_ref| / Y_ref on the scene-linear frames (Y in cd m^-2);
//     pixels whose reference luminance is below kMinReferenceLuminance_cd_m2 have no relative
//     error (NaN) and are left out of the statistics;
//   * CIEDE2000 between the two display-referred 8-bit sRGB frames (the same OCIO view and
//     exposure for both), with core/compare's CIELAB and CIEDE2000 (the ones `skyrender diff` uses).
// Statistics: the p-th percentile is the nearest-rank one, sorted[ceil(p/100 n) - 1]; the median
// is the 50th percentile.
#include <cstdint>
#include <limits>
#include <vector>

#include "core/common/rgb.h"
#include "core/output/frame_image.h"
#include "core/render/frame_renderer.h"

namespace skyrender {

inline constexpr double kMinReferenceLuminance_cd_m2 = 1e-6;

// |Y - Y_ref| / Y_ref, NaN when Y_ref < kMinReferenceLuminance_cd_m2 or either is not finite.
double relative_luminance_error(Rgb test, Rgb reference);

// Nearest-rank percentile of finite values (NaN for none); `values` is reordered.
double percentile_nearest_rank(std::vector<double>& values, double p);

struct ErrorStats {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t pixels = 0;  // pixels of the set (sky, terrain or all)
  std::size_t lum_pixels = 0;  // of which with a relative luminance error
  double lum_rel_err_median = kNaN, lum_rel_err_p95 = kNaN;
  double de2000_mean = kNaN, de2000_p95 = kNaN;
};

struct FrameErrors {
  ErrorStats all, sky, terrain;  // terrain: every object pixel (HitKind kTerrain and kGround)
  std::vector<float> lum_rel_err;  // per pixel (NaN where undefined)
  std::vector<float> de2000;       // per pixel
};

// test/truth: scene-linear frames of the same size; *_rgb8: their display encodings
// (width * height * 3 bytes); kinds: what each pixel's primary ray met (the same for both).
FrameErrors compare_frames(const FrameImage& test, const std::vector<std::uint8_t>& test_rgb8, const FrameImage& truth,
                           const std::vector<std::uint8_t>& truth_rgb8, const std::vector<HitKind>& kinds);

}  // namespace skyrender
