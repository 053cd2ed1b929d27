#include "core/bench_suite/error_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/compare/ciede2000.h"

namespace skyrender {
namespace {

ErrorStats statistics(const std::vector<float>& lum, const std::vector<float>& de, const std::vector<HitKind>& kinds,
                      int which /* 0 all, 1 sky, 2 terrain */) {
  ErrorStats s;
  std::vector<double> l, d;
  double de_sum = 0.0;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const bool sky = kinds[i] == HitKind::kSky;
    if ((which == 1 && !sky) || (which == 2 && sky)) continue;
    ++s.pixels;
    if (std::isfinite(lum[i])) l.push_back(lum[i]);
    d.push_back(de[i]);
    de_sum += de[i];
  }
  s.lum_pixels = l.size();
  s.lum_rel_err_median = percentile_nearest_rank(l, 50.0);
  s.lum_rel_err_p95 = percentile_nearest_rank(l, 95.0);
  if (!d.empty()) s.de2000_mean = de_sum / static_cast<double>(d.size());
  s.de2000_p95 = percentile_nearest_rank(d, 95.0);
  return s;
}

}  // namespace

double relative_luminance_error(Rgb test, Rgb reference) {
  const double y = luminance(test), y_ref = luminance(reference);
  if (!std::isfinite(y) || !std::isfinite(y_ref) || y_ref < kMinReferenceLuminance_cd_m2) return std::nan("");
  return std::abs(y - y_ref) / y_ref;
}

double percentile_nearest_rank(std::vector<double>& v, double p) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::nan("");
  const double rank = std::ceil(p / 100.0 * static_cast<double>(v.size()));
  const std::size_t k = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(v.size()))) - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

FrameErrors compare_frames(const FrameImage& test, const std::vector<std::uint8_t>& test_rgb8, const FrameImage& truth,
                           const std::vector<std::uint8_t>& truth_rgb8, const std::vector<HitKind>& kinds) {
  const std::size_t n = truth.pixels.size();
  if (test.pixels.size() != n || kinds.size() != n || test_rgb8.size() != 3 * n || truth_rgb8.size() != 3 * n)
    throw std::invalid_argument("compare_frames: frames, display encodings and hit kinds differ in size");
  FrameErrors e;
  e.lum_rel_err.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    e.lum_rel_err[i] = static_cast<float>(relative_luminance_error(test.pixels[i], truth.pixels[i]));
  e.de2000 = ciede2000_srgb8(truth_rgb8, test_rgb8);
  e.all = statistics(e.lum_rel_err, e.de2000, kinds, 0);
  e.sky = statistics(e.lum_rel_err, e.de2000, kinds, 1);
  e.terrain = statistics(e.lum_rel_err, e.de2000, kinds, 2);
  return e;
}

}  // namespace skyrender
