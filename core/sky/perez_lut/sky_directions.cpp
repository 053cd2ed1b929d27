#include "core/sky/perez_lut/sky_directions.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/common/earth.h"
#include "core/sky/perez_lut/perez.h"

namespace skyrender {

std::string_view to_string(DirectionSet s) { return s == DirectionSet::kThesis271 ? "thesis271" : "dense"; }

std::vector<SkyDirectionDeg> thesis271_directions_deg() {
  std::vector<SkyDirectionDeg> d{{0.0, 0.0}};
  for (int ring = 1; ring <= 9; ++ring)
    for (int a = 0; a < 30; ++a) d.push_back({10.0 * ring, 12.0 * a});
  return d;
}

std::vector<SkyDirection> make_sky_directions(DirectionSet set, double altitude_m) {
  constexpr double kDeg = kPi / 180.0;
  std::vector<SkyDirection> dirs;
  if (set == DirectionSet::kThesis271) {
    for (const SkyDirectionDeg& d : thesis271_directions_deg()) dirs.push_back({d.zenith_deg * kDeg, d.azimuth_deg * kDeg});
    return dirs;
  }
  const double dip = horizon_dip_rad(altitude_m);
  std::vector<double> rings_deg;
  for (int t = 5; t <= 80; t += 5) rings_deg.push_back(t);
  for (double t : {84.0, 87.0, 89.0}) rings_deg.push_back(t);
  dirs.push_back({0.0, 0.0});
  for (double t : rings_deg)
    for (int a = 0; a <= 24; ++a) dirs.push_back({true_zenith_rad(t * kDeg, dip), 7.5 * a * kDeg});
  return dirs;
}

glm::dvec3 to_sun_frame(const SkyDirection& d) {
  const double s = std::sin(d.zenith_rad);
  return {s * std::cos(d.azimuth_rad), s * std::sin(d.azimuth_rad), std::cos(d.zenith_rad)};
}

double angle_to_sun_rad(const glm::dvec3& v, double sun_zenith_rad) {
  const glm::dvec3 sun{std::sin(sun_zenith_rad), 0.0, std::cos(sun_zenith_rad)};
  // atan2(|v x s|, v . s) is accurate near 0 and pi, where acos(v . s) loses half its digits.
  return std::atan2(glm::length(glm::cross(v, sun)), glm::dot(v, sun));
}

}  // namespace skyrender
