#include "core/scene/flight_path.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_access.hpp>

#include "core/common/earth.h"
#include "core/common/math_constants.h"

namespace skyrender {
namespace {


// Basis as a rotation: columns (right, up, -forward), a proper rotation for a right-handed basis.
glm::dquat to_quat(const CameraPose& p) { return glm::normalize(glm::quat_cast(glm::dmat3(p.right, p.up, -p.forward))); }

// Index k of the keyframe interval [t_k, t_{k+1}] holding t, and the fraction u in it.
std::pair<std::size_t, double> locate(const std::vector<double>& times, double t) {
  if (times.size() == 1 || t <= times.front()) return {0, 0.0};
  if (t >= times.back()) return {times.size() - 2, 1.0};
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  return {k, (t - times[k]) / (times[k + 1] - times[k])};
}

}  // namespace

glm::dvec3 SunDirection::world() const {
  const double z = zenith_deg * kDegToRad, a = azimuth_deg * kDegToRad;
  // Azimuth clockwise from north (+y) toward east (+x).
  return {std::sin(z) * std::sin(a), std::sin(z) * std::cos(a), std::cos(z)};
}

CameraPose look_at(const glm::dvec3& position_world, const glm::dvec3& target_world) {
  const earth::LocalFrame f = earth::local_frame(position_world);
  CameraPose p;
  p.position_world = position_world;
  p.forward = glm::normalize(target_world - position_world);
  glm::dvec3 up_hint = f.up;
  if (std::abs(glm::dot(p.forward, up_hint)) > 0.999999) up_hint = f.north;
  p.right = glm::normalize(glm::cross(p.forward, up_hint));
  p.up = glm::cross(p.right, p.forward);
  return p;
}

CameraPose from_angles(const glm::dvec3& position_world, double heading_deg, double pitch_deg, double roll_deg) {
  const earth::LocalFrame f = earth::local_frame(position_world);
  const double h = heading_deg * kDegToRad, pt = pitch_deg * kDegToRad, r = roll_deg * kDegToRad;
  const glm::dvec3 level_forward = std::sin(h) * f.east + std::cos(h) * f.north;
  const glm::dvec3 level_right = std::cos(h) * f.east - std::sin(h) * f.north;
  CameraPose p;
  p.position_world = position_world;
  p.forward = std::cos(pt) * level_forward + std::sin(pt) * f.up;
  const glm::dvec3 up0 = glm::cross(level_right, p.forward);
  // Roll: right wing down is a rotation about forward that tilts right toward -up.
  p.right = std::cos(r) * level_right - std::sin(r) * up0;
  p.up = std::sin(r) * level_right + std::cos(r) * up0;
  return p;
}

FlightPath::FlightPath(const FlightSettings& flight, const SunSettings& sun) : sun_(sun.keyframes) {
  bool all_targets = true;
  for (const auto& k : flight.keyframes) {
    times_s_.push_back(k.time_s);
    positions_.push_back(k.position_m);
    all_targets = all_targets && k.look_at_m.has_value();
  }
  for (const auto& k : flight.keyframes) {
    if (all_targets) {
      targets_.push_back(*k.look_at_m);
    } else {
      const glm::dvec3 pw = earth::map_to_world(k.position_m.x, k.position_m.y, k.position_m.z);
      const CameraPose p = k.look_at_m ? look_at(pw, earth::map_to_world(k.look_at_m->x, k.look_at_m->y, k.look_at_m->z))
                                       : from_angles(pw, k.heading_deg, k.pitch_deg, k.roll_deg);
      rotations_.push_back(to_quat(p));
    }
  }
}

// Cubic Hermite with non-uniform Catmull-Rom tangents (see the header).
glm::dvec3 FlightPath::spline(const std::vector<glm::dvec3>& p, double t_s) const {
  if (p.size() == 1) return p[0];
  const auto [k, u] = locate(times_s_, t_s);
  const std::size_t n = p.size();
  auto tangent = [&](std::size_t i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == n ? n - 1 : i + 1;
    return (p[b] - p[a]) / (times_s_[b] - times_s_[a]);
  };
  const double dt = times_s_[k + 1] - times_s_[k];
  const glm::dvec3 m0 = tangent(k) * dt, m1 = tangent(k + 1) * dt;
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p[k] + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p[k + 1] + (u3 - u2) * m1;
}

glm::dvec3 FlightPath::position_map_m(double t_s) const { return spline(positions_, t_s); }

CameraPose FlightPath::pose(double t_s) const {
  const glm::dvec3 pm = position_map_m(t_s);
  const glm::dvec3 pw = earth::map_to_world(pm.x, pm.y, pm.z);
  if (!targets_.empty()) {
    const glm::dvec3 tm = spline(targets_, t_s);
    return look_at(pw, earth::map_to_world(tm.x, tm.y, tm.z));
  }
  glm::dquat q = rotations_[0];
  if (rotations_.size() > 1) {
    const auto [k, u] = locate(times_s_, t_s);
    q = glm::normalize(glm::slerp(rotations_[k], rotations_[k + 1], u));
  }
  const glm::dmat3 m = glm::mat3_cast(q);
  CameraPose p;
  p.position_world = pw;
  p.right = glm::column(m, 0);
  p.up = glm::column(m, 1);
  p.forward = -glm::column(m, 2);
  return p;
}

SunDirection FlightPath::sun(double t_s) const {
  if (sun_.size() == 1) return {sun_[0].zenith_deg, sun_[0].azimuth_deg};
  std::vector<double> times;
  for (const auto& s : sun_) times.push_back(s.time_s);
  const auto [k, u] = locate(times, t_s);
  double da = std::fmod(sun_[k + 1].azimuth_deg - sun_[k].azimuth_deg, 360.0);
  if (da > 180.0) da -= 360.0;
  if (da < -180.0) da += 360.0;
  return {sun_[k].zenith_deg + u * (sun_[k + 1].zenith_deg - sun_[k].zenith_deg), sun_[k].azimuth_deg + u * da};
}

}  // namespace skyrender
