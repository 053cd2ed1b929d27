#include "core/sky/perez_lut/altitude_interpolation.h"

#include <algorithm>
#include <cmath>

namespace skyrender {

std::string_view to_string(AltitudeInterpolation s) {
  return s == AltitudeInterpolation::kLagrange ? "lagrange" : "log-luminance";
}

LayerWeights altitude_weights(AltitudeInterpolation scheme, std::span<const double> z, double h) {
  const std::size_t n = z.size();
  LayerWeights out;
  out.w.assign(n, 0.0);
  if (n == 1 || h <= z.front()) {
    out.w[0] = 1.0;
    out.first = 0;
    out.count = 1;
    return out;
  }
  if (h >= z.back()) {
    out.w[n - 1] = 1.0;
    out.first = n - 1;
    out.count = 1;
    return out;
  }
  // The interval [z_k, z_k+1) holding h; at a layer altitude, that layer's value exactly.
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(z.begin(), z.end(), h) - z.begin()) - 1;
  if (h == z[k]) {
    out.w[k] = 1.0;
    out.first = k;
    out.count = 1;
    return out;
  }
  if (scheme == AltitudeInterpolation::kLogLuminance || n < 4) {
    const double t = (h - z[k]) / (z[k + 1] - z[k]);
    out.w[k] = 1.0 - t;
    out.w[k + 1] = t;
    out.first = k;
    out.count = 2;
    return out;
  }
  // Four nodes around the interval, the window moving only at node altitudes.
  const std::size_t first = std::min(k > 0 ? k - 1 : 0, n - 4);
  for (std::size_t j = first; j < first + 4; ++j) {
    // l_j(h) = prod_{m != j} (h - z_m) / (z_j - z_m): exactly 1 at z_j and 0 at the other nodes.
    double l = 1.0;
    for (std::size_t m = first; m < first + 4; ++m)
      if (m != j) l *= (h - z[m]) / (z[j] - z[m]);
    out.w[j] = l;
  }
  out.first = first;
  out.count = 4;
  return out;
}

Yxy interpolate_layers(AltitudeInterpolation scheme, const LayerWeights& weights, std::span<const Yxy> v) {
  Yxy out{0.0, 0.0, 0.0};
  if (weights.count == 1) return v[weights.first];
  if (scheme == AltitudeInterpolation::kLogLuminance) {
    double lnY = 0.0;
    for (std::size_t j = weights.first; j < weights.first + weights.count; ++j) {
      lnY += weights.w[j] * std::log(std::max(v[j].Y, 1e-300));
      out.x += weights.w[j] * v[j].x;
      out.y += weights.w[j] * v[j].y;
    }
    out.Y = std::exp(lnY);
    return out;
  }
  for (std::size_t j = weights.first; j < weights.first + weights.count; ++j) {
    out.Y += weights.w[j] * v[j].Y;
    out.x += weights.w[j] * v[j].x;
    out.y += weights.w[j] * v[j].y;
  }
  // Lagrange overshoot can leave the space of colours.
  out.Y = std::max(0.0, out.Y);
  out.x = std::clamp(out.x, 1e-6, 1.0 - 1e-6);
  out.y = std::clamp(out.y, 1e-6, 1.0 - out.x);
  return out;
}

}  // namespace skyrender
