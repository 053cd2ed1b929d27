// The embedded default terrain: fBm of gradient noise on a square grid (heightfield.h): ridged
// mountain ranges over rolling lowland (relative_elevation below).
//
// Determinism: every sample depends only on its own (i, j) and the settings, through 64-bit
// integer hashing and IEEE double +, -, *, /, abs and floor (all exact or exactly rounded, no
// libm transcendental), summed in a fixed octave order, and this file is compiled with
// -ffp-contract=off (raytrace/CMakeLists.txt) so no compiler fuses a*b+c into an FMA on one
// machine and not on another. So the bytes are the same on every machine and thread count.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/common/error.h"
#include "core/terrain/heightfield.h"

namespace skyrender {
namespace {

// SplitMix64's output function: a bijective avalanche of 64 bits (any input bit flips about half
// of the output bits), so neighbouring lattice points get unrelated values.
std::uint64_t mix64(std::uint64_t z) {
  z ^= z >> 30;
  z *= 0xbf58476d1ce4e5b9ull;
  z ^= z >> 27;
  z *= 0x94d049bb133111ebull;
  z ^= z >> 31;
  return z;
}

// The gradient of lattice point (ix, iy) of one octave: two hash fields, each uniform in [-1, 1).
glm::dvec2 lattice_gradient(std::uint64_t octave_key, std::int64_t ix, std::int64_t iy) {
  // Odd multipliers (from the golden ratio and xxHash) spread the two coordinates over all 64
  // bits before the avalanche.
  const std::uint64_t h = mix64(octave_key + std::uint64_t(ix) * 0x9e3779b97f4a7c15ull + std::uint64_t(iy) * 0xc2b2ae3d27d4eb4full);
  return {double(h >> 32) * 0x1.0p-31 - 1.0, double(h & 0xffffffffull) * 0x1.0p-31 - 1.0};
}

// Quintic fade 6t^5 - 15t^4 + 10t^3: zero first and second derivatives at the lattice points, so
// the terrain has no creases along the lattice lines.
double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// Gradient (Perlin-style) noise at lattice coordinates (u, v): each corner contributes the plane
// through zero with its gradient, blended by the fade. Zero at the lattice points, roughly in
// [-1, 1] after the 1.5 gain; its zero crossings are curved lines, which the ridges follow
// (value noise would give lattice-aligned, boxy ridges).
double gradient_noise(std::uint64_t octave_key, double u, double v) {
  const double fu = std::floor(u), fv = std::floor(v);
  const auto ix = std::int64_t(fu), iy = std::int64_t(fv);
  const double x = u - fu, y = v - fv;
  const auto corner = [&](int dx, int dy) {
    const glm::dvec2 g = lattice_gradient(octave_key, ix + dx, iy + dy);
    return g.x * (x - dx) + g.y * (y - dy);
  };
  const double su = fade(x), sv = fade(y);
  const double c00 = corner(0, 0), c10 = corner(1, 0), c01 = corner(0, 1), c11 = corner(1, 1);
  return 1.5 * ((c00 + (c10 - c00) * su) * (1.0 - sv) + (c01 + (c11 - c01) * su) * sv);
}

struct Octave {
  std::uint64_t key;
  double inv_wavelength_per_m;
  double amplitude;
  // Each octave's lattice is rotated (by a further atan(3/4) = 36.9 deg per octave) and shifted,
  // so that the lattices of the octaves do not line up into visible axis-aligned structure.
  double cos_a, sin_a, offset;
};

double noise_at(const Octave& o, double x_m, double y_m) {
  const double u = (o.cos_a * x_m - o.sin_a * y_m) * o.inv_wavelength_per_m + o.offset;
  const double v = (o.sin_a * x_m + o.cos_a * y_m) * o.inv_wavelength_per_m + o.offset;
  return gradient_noise(o.key, u, v);
}

// Cubic smoothstep from 0 at e0 to 1 at e1: 3t^2 - 2t^3.
double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Elevation in arbitrary units (rescaled afterwards) at a map point, metres from the grid corner:
//   rolling lowland   sum_k a_k n_k                      (plain fBm of the octaves' noise n_k)
//   mountain ranges   sum_k a_k w_k (1 - |n_k|)^2        (ridged fBm: crests where n_k = 0)
//   elevation         0.15 rolling + mask * ranges
// The ridge weight w_k = clamp(2 r_{k-1}, 0, 1) of the octave above puts fine detail on the
// crests and leaves the valley floors smooth; the mask (a low-frequency noise through a
// smoothstep) keeps ranges apart, with broad valleys and plains between them.
double relative_elevation(const std::vector<Octave>& octaves, const Octave& mask, double x_m, double y_m) {
  double rolling = 0.0, ranges = 0.0, weight = 1.0;
  for (const Octave& o : octaves) {
    const double n = noise_at(o, x_m, y_m);
    rolling += o.amplitude * n;
    double ridge = 1.0 - std::abs(n);
    ridge *= ridge * weight;
    weight = std::clamp(2.0 * ridge, 0.0, 1.0);
    ranges += o.amplitude * ridge;
  }
  const double m = smoothstep(-0.3, 0.5, noise_at(mask, x_m, y_m));
  return 0.15 * rolling + m * ranges;
}

void validate(const FbmSettings& s) {
  const auto fail = [](const std::string& what) { throw InputError("fbm terrain settings: " + what); };
  if (s.samples < 2) fail("expected at least 2 samples per side, got " + std::to_string(s.samples));
  if (s.samples > 32768) fail("expected at most 32768 samples per side, got " + std::to_string(s.samples));
  if (!(s.size_m > 0.0) || !std::isfinite(s.size_m)) fail("expected a positive finite size_m");
  if (!(s.relief_m >= 0.0) || !std::isfinite(s.relief_m)) fail("expected a finite relief_m >= 0");
  if (!std::isfinite(s.lowest_height_m)) fail("expected a finite lowest_height_m");
  if (s.octaves < 1) fail("expected at least 1 octave, got " + std::to_string(s.octaves));
  if (!(s.base_wavelength_m > 0.0) || !std::isfinite(s.base_wavelength_m)) fail("expected a positive base_wavelength_m");
  if (!(s.persistence > 0.0) || !std::isfinite(s.persistence)) fail("expected a positive finite persistence");
}

}  // namespace

Heightfield make_fbm_heightfield(const FbmSettings& settings) {
  validate(settings);
  Heightfield hf;
  hf.width = hf.height = settings.samples;
  hf.spacing_m = settings.size_m / (settings.samples - 1);

  // Octave k: wavelength base / 2^k, amplitude persistence^k, lattice rotated by k * 36.9 deg
  // (cos, sin advanced by the exact rotation (4/5, 3/5)). Octaves finer than two sample spacings
  // (Nyquist) are dropped; the first is always kept.
  std::vector<Octave> octaves;
  double wavelength_m = settings.base_wavelength_m, amplitude = 1.0, c = 1.0, s = 0.0;
  for (int k = 0; k < settings.octaves; ++k) {
    if (k > 0 && wavelength_m < 2.0 * hf.spacing_m) break;
    const std::uint64_t key = mix64(settings.seed ^ mix64(0x9e3779b97f4a7c15ull * std::uint64_t(k + 1)));
    octaves.push_back({key, 1.0 / wavelength_m, amplitude, c, s, 0.37 * k});
    wavelength_m *= 0.5;
    amplitude *= settings.persistence;
    const double c_next = 0.8 * c - 0.6 * s, s_next = 0.6 * c + 0.8 * s;
    c = c_next;
    s = s_next;
  }

  // The mountain mask: one noise octave at twice the base wavelength, its own key and rotation.
  const Octave mask{mix64(settings.seed ^ 0x6a09e667f3bcc909ull), 0.5 / settings.base_wavelength_m, 1.0, 0.6, -0.8, 0.19};

  const int n = settings.samples;
  std::vector<double> raw(std::size_t(n) * n);
  tbb::parallel_for(tbb::blocked_range<int>(0, n), [&](const tbb::blocked_range<int>& rows) {
    for (int j = rows.begin(); j != rows.end(); ++j) {
      const double y_m = j * hf.spacing_m;  // from the grid corner: lattice coordinates stay >= 0
      for (int i = 0; i < n; ++i) raw[std::size_t(j) * n + i] = relative_elevation(octaves, mask, i * hf.spacing_m, y_m);
    }
  });

  // Rescale so that min..max spans [lowest, lowest + relief] exactly.
  const auto [lo, hi] = std::minmax_element(raw.begin(), raw.end());
  const double raw_min = *lo, raw_range = *hi - *lo;
  hf.height_m.resize(raw.size());
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const double t = raw_range > 0.0 ? (raw[k] - raw_min) / raw_range : 0.0;
    hf.height_m[k] = float(settings.lowest_height_m + settings.relief_m * t);
  }
  hf.cache_gradients();
  hf.cache_shading();
  return hf;
}

}  // namespace skyrender
