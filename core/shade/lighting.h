#pragma once
// Lighting: the radiance L0 of a lit object (terrain, the ground sphere), shared by every model so
// that a comparison of models measures only what each does along the view path.
//
//   L0 = albedo / pi * ( E_sun(r, mu_s) * max(0, n . s) * V  +  E_sky(r, mu_s) * (1 + n . up) / 2 )
//
// E_sun: the solar irradiance at normal incidence transmitted from the top of the atmosphere to
// radius r (the reference atmosphere's transmittance, spectral, then to RGB); V: 1 when the sun is
// not occluded by terrain (an occlusion ray; 1 when shadows are off). E_sky: the diffuse sky
// irradiance on a horizontal surface at radius r, from the reference solver; the factor
// (1 + n . up) / 2 is the sky-view factor of a surface tilted away from the vertical (an
// isotropic sky approximation, the same for every model). Units: E in photometric RGB (lux),
// L0 in cd m^-2 (core/common/rgb.h).
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "core/common/rgb.h"
#include "core/spectral/spectrum.h"

namespace skyrender {

// Spectral quantity as a function of (radius r in metres, cosine of the sun zenith mu_s at r).
using RadialSunFunction = std::function<Spectrum(double r_m, double mu_s)>;

// RGB tables of the sun's and the sky's irradiance over altitude and mu_s, bilinear, built from
// spectral functions once per atmosphere (not per frame, not per pixel). Both are read at the same
// point, so they share one grid and one index computation.
class SunSkyTable {
 public:
  struct Entry {
    Rgb sun, sky;
  };
  SunSkyTable() = default;
  SunSkyTable(const RadialSunFunction& sun, const RadialSunFunction& sky, double max_altitude_m);
  Entry lookup(double altitude_m, double mu_s) const;
  // The renderer's form: lanes [0, n) of altitude_m, mu_s (n a multiple of FloatV's width), the
  // same grid and weights with the index math in float on lanes, the four entries read per lane:
  // into sun_* and sky_* (structure of arrays).
  void lookup_lanes(const float* altitude_m, const float* mu_s, int n, float* sun_r, float* sun_g, float* sun_b, float* sky_r,
                    float* sky_g, float* sky_b) const;

  // Altitudes: quadratic spacing, denser near the ground. mu_s in [kMinMuS, 1] through
  // t = sign(mu_s) sqrt(|mu_s|), uniform in t: denser near the horizon, where the sun's
  // transmittance changes fastest (2 % bilinear error at mu_s = 0.05 with uniform mu_s steps).
  static constexpr int kAltitudes = 192;  // 70 m apart at 750 m: the sun at the horizon dims fast with depth
  static constexpr int kMuS = 512;
  static constexpr double kMinMuS = -0.3;
  static const double kMinT;  // t at kMinMuS, the axis's first node: -sqrt(-kMinMuS)

 private:
  double max_altitude_m_ = 0.0;
  std::vector<Entry> values_;  // [altitude][mu_s]
};

// Surface points of one tile of the renderer, structure of arrays, for Lighting::radiance_lanes:
// `count` used, padded by the caller to a multiple of kMaxFloatLanes (float_lanes.h) with copies.
struct SurfaceLanes {
  static constexpr int kCapacity = 256;  // one 16 x 16 tile
  int count = 0;
  alignas(32) float altitude_m[kCapacity];   // above the ground sphere
  alignas(32) float up_x[kCapacity], up_y[kCapacity], up_z[kCapacity];  // unit local vertical
  alignas(32) float normal_x[kCapacity], normal_y[kCapacity], normal_z[kCapacity];  // unit
  alignas(32) float albedo_r[kCapacity], albedo_g[kCapacity], albedo_b[kCapacity];
  alignas(32) float sun_visible[kCapacity];  // 1 or 0
};

struct SurfacePoint {
  glm::dvec3 position_world{0.0};
  glm::dvec3 normal_world{0.0, 0.0, 1.0};  // unit shading normal
  Rgb albedo{0.1f};
  bool sun_visible = true;
};

class Lighting {
 public:
  // `sun_transmittance(r, mu_s)`: spectral transmittance from r to the top toward the sun;
  // `sky_irradiance(r, mu_s)`: diffuse horizontal sky irradiance, W m^-2 nm^-1.
  Lighting(const RadialSunFunction& sun_transmittance, const RadialSunFunction& sky_irradiance);

  // L0 of a surface point lit by the sun in direction `sun_world` (unit, world frame).
  Rgb radiance(const SurfacePoint& p, const glm::dvec3& sun_world) const;
  // The renderer's form, in float on FloatV lanes over lanes [0, padded count) of `s` (the table's
  // four entries read lane by lane; `sun` the unit direction to the sun): L0 into r, g, b. The same
  // bits whatever the lane width; agrees with radiance() to float precision (tested).
  void radiance_lanes(const SurfaceLanes& s, const glm::vec3& sun, float* r, float* g, float* b) const;
  Rgb sun_irradiance(double altitude_m, double mu_s) const { return table_.lookup(altitude_m, mu_s).sun; }
  Rgb sky_irradiance(double altitude_m, double mu_s) const { return table_.lookup(altitude_m, mu_s).sky; }

 private:
  SunSkyTable table_;
};

}  // namespace skyrender
