#include "core/compare/ciede2000.h"
#include "core/common/math_constants.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace skyrender {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kPow25_7 = 6103515625.0;  // 25^7

// Hue angle in degrees in [0, 360); 0 for a neutral colour (Sharma et al., eq. 4).
double hue_deg(double b, double a_prime) {
  if (b == 0.0 && a_prime == 0.0) return 0.0;
  const double h = std::atan2(b, a_prime) / kDeg;
  return h < 0.0 ? h + 360.0 : h;
}

}  // namespace

double ciede2000(const Lab& p, const Lab& q) {
  // 1. a' from the chroma-dependent G factor, C', h'.
  const double c_ab_mean = 0.5 * (std::hypot(p.a, p.b) + std::hypot(q.a, q.b));
  const double c7 = std::pow(c_ab_mean, 7.0);
  const double g = 0.5 * (1.0 - std::sqrt(c7 / (c7 + kPow25_7)));
  const double a1 = (1.0 + g) * p.a, a2 = (1.0 + g) * q.a;
  const double c1 = std::hypot(a1, p.b), c2 = std::hypot(a2, q.b);
  const double h1 = hue_deg(p.b, a1), h2 = hue_deg(q.b, a2);

  // 2. dL', dC', dH'.
  const double dl = q.L - p.L;
  const double dc = c2 - c1;
  double dh = 0.0;
  if (c1 * c2 != 0.0) {
    dh = h2 - h1;
    if (dh > 180.0) dh -= 360.0;
    else if (dh < -180.0) dh += 360.0;
  }
  const double dH = 2.0 * std::sqrt(c1 * c2) * std::sin(0.5 * dh * kDeg);

  // 3. Means, weighting functions, rotation term.
  const double l_mean = 0.5 * (p.L + q.L);
  const double c_mean = 0.5 * (c1 + c2);
  double h_mean = h1 + h2;
  if (c1 * c2 != 0.0) {
    if (std::abs(h1 - h2) <= 180.0) h_mean *= 0.5;
    else if (h1 + h2 < 360.0) h_mean = 0.5 * (h1 + h2 + 360.0);
    else h_mean = 0.5 * (h1 + h2 - 360.0);
  }
  const double t = 1.0 - 0.17 * std::cos((h_mean - 30.0) * kDeg) + 0.24 * std::cos(2.0 * h_mean * kDeg) +
                   0.32 * std::cos((3.0 * h_mean + 6.0) * kDeg) - 0.20 * std::cos((4.0 * h_mean - 63.0) * kDeg);
  const double d_theta_deg = 30.0 * std::exp(-std::pow((h_mean - 275.0) / 25.0, 2.0));
  const double c_mean7 = std::pow(c_mean, 7.0);
  const double r_c = 2.0 * std::sqrt(c_mean7 / (c_mean7 + kPow25_7));
  const double l50 = (l_mean - 50.0) * (l_mean - 50.0);
  const double s_l = 1.0 + 0.015 * l50 / std::sqrt(20.0 + l50);
  const double s_c = 1.0 + 0.045 * c_mean;
  const double s_h = 1.0 + 0.015 * c_mean * t;
  const double r_t = -std::sin(2.0 * d_theta_deg * kDeg) * r_c;

  const double tl = dl / s_l, tc = dc / s_c, th = dH / s_h;
  return std::sqrt(std::max(0.0, tl * tl + tc * tc + th * th + r_t * tc * th));
}

DeltaEStats delta_e_stats(const std::vector<float>& de) {
  DeltaEStats s;
  if (de.empty()) return s;
  double sum = 0.0;  // in index order: the same bytes whatever computed the values
  for (std::size_t i = 0; i < de.size(); ++i) {
    sum += de[i];
    if (de[i] > s.max) {
      s.max = de[i];
      s.max_index = i;
    }
  }
  s.mean = sum / static_cast<double>(de.size());
  std::vector<float> sorted = de;
  const std::size_t rank = static_cast<std::size_t>(0.95 * static_cast<double>(sorted.size() - 1));
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(rank), sorted.end());
  s.p95 = sorted[rank];
  return s;
}

std::vector<float> ciede2000_srgb8(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
  if (a.size() != b.size() || a.size() % 3 != 0) throw std::invalid_argument("ciede2000_srgb8: buffers of different sizes");
  const std::size_t n = a.size() / 3;
  std::vector<float> de(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const Lab la = srgb8_to_lab(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
      const Lab lb = srgb8_to_lab(b[3 * i], b[3 * i + 1], b[3 * i + 2]);
      de[i] = static_cast<float>(ciede2000(la, lb));
    }
  });
  return de;
}

}  // namespace skyrender
