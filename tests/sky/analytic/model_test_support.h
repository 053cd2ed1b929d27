#pragma once
// Helpers shared by the model tests: directions in the sun frame and the hard-case grids.
#include <cmath>
#include <vector>

#include <glm/vec3.hpp>

#include "core/common/earth.h"
#include "core/common/rgb.h"
#include "core/sky/atmosphere_model.h"

namespace skyrender::model_test {

inline constexpr double kDeg = kPi / 180.0;

// View direction of zenith angle theta and azimuth phi from the sun's (sun frame).
inline glm::dvec3 view_dir(double zenith_deg, double azimuth_deg) {
  const double t = zenith_deg * kDeg, p = azimuth_deg * kDeg;
  return {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
}

inline SkyConditions conditions(double altitude_m, double sun_zenith_deg) {
  SkyConditions c;
  c.observer_altitude_m = altitude_m;
  c.sun_zenith_rad = sun_zenith_deg * kDeg;
  return c;
}

// An atmosphere at turbidity T (the default one unless given): a model's aerosol amount is fixed
// when the model is built, so a test of several turbidities builds a model for each.
inline AtmosphereParameters at_turbidity(double turbidity, AtmosphereParameters p = {}) {
  p.turbidity = turbidity;
  return p;
}

inline bool finite_non_negative(Rgb c) { return is_finite(c) && c.r >= 0.0f && c.g >= 0.0f && c.b >= 0.0f; }

// The hard views: zenith, nadir, the horizontal toward and away from the sun and across, the sun's
// own direction, and a few directions below the horizontal.
inline std::vector<glm::dvec3> hard_views(double sun_zenith_deg) {
  std::vector<glm::dvec3> v = {view_dir(0, 0),     view_dir(180, 0),  view_dir(90, 0),  view_dir(90, 180),
                               view_dir(90, 90),   view_dir(89.999, 0), view_dir(90.001, 0), view_dir(95, 0),
                               view_dir(120, 180), view_dir(45, 30)};
  v.push_back(view_dir(sun_zenith_deg, 0));
  return v;
}

}  // namespace skyrender::model_test
