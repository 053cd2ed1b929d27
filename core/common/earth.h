#pragma once
// Geometry of the spherical Earth shared by the renderer and every model.
//
// The renderer's world frame: metres, origin on the ground sphere below the terrain centre,
// +z up there, so the Earth's centre is at (0, 0, -R_g). Altitude is measured above the ground
// sphere of radius R_g = 6360 km (docs/spec/reference-atmosphere.md, "Geometry").
#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>
#include <glm/geometric.hpp>

#include "core/common/math_constants.h"

namespace skyrender::earth {

inline constexpr double kGroundRadius_m = 6360e3;
inline constexpr double kTopRadius_m = 6420e3;  // top of the reference atmosphere (60 km)

inline glm::dvec3 centre() { return {0.0, 0.0, -kGroundRadius_m}; }

// Altitude (m) of a world point above the ground sphere.
inline double altitude_m(const glm::dvec3& p_world) { return glm::length(p_world - centre()) - kGroundRadius_m; }

// Local "up" (unit) at a world point.
inline glm::dvec3 up(const glm::dvec3& p_world) { return glm::normalize(p_world - centre()); }

// Radius at distance d along a ray leaving radius r with cos(zenith) mu:
//   r(d) = sqrt(d^2 + 2 r mu d + r^2)   (law of cosines; exact, no flat-Earth approximation).
inline double radius_along_ray_m(double r_m, double mu, double d_m) {
  return std::sqrt(std::max(0.0, d_m * d_m + 2.0 * r_m * mu * d_m + r_m * r_m));
}

// Distance from radius r (cos zenith mu) to the ground sphere, or a negative value when the ray
// misses it. Uses the stable form of the quadratic root.
inline double distance_to_ground_m(double r_m, double mu) {
  const double R = kGroundRadius_m;
  const double disc = r_m * r_m * (mu * mu - 1.0) + R * R;
  if (mu >= 0.0 || disc < 0.0) return -1.0;
  return std::max(0.0, -r_m * mu - std::sqrt(disc));
}

// Distance from radius r (<= top) along mu to the top of the atmosphere.
inline double distance_to_top_m(double r_m, double mu) {
  const double Rt = kTopRadius_m;
  const double disc = r_m * r_m * (mu * mu - 1.0) + Rt * Rt;
  return std::max(0.0, -r_m * mu + std::sqrt(std::max(0.0, disc)));
}

// Cosine of the zenith angle of the geometric horizon seen from radius r: the ray that grazes the
// ground sphere. mu_horizon = -sqrt(1 - (R/r)^2); 0 at the ground, -0.0977 (dip 5.6 deg) at 30 km.
inline double mu_horizon(double r_m) {
  const double q = kGroundRadius_m / std::max(r_m, kGroundRadius_m);
  return -std::sqrt(std::max(0.0, 1.0 - q * q));
}

}  // namespace skyrender::earth

namespace skyrender::earth {

// Map coordinates (x east, y north, metres in the tangent plane at the terrain centre; h altitude)
// to the world frame, by the gnomonic mapping: the point lies on the ray from the Earth's centre
// through (x, y) on the tangent plane, at radius R_g + h. Its altitude is exactly h.
//   p = C + (R_g + h) normalize(x, y, R_g); the z component written as
//   (R_g + h) R_g / L - R_g = (h R_g - R_g (x^2 + y^2) / (L + R_g)) / L,  L = |(x, y, R_g)|,
// which avoids subtracting two numbers of 6.4e6 m (the terrain's vertices and the camera use this
// one function: core/terrain/heightfield.cpp).
inline glm::dvec3 map_to_world(double x_m, double y_m, double h_m) {
  const double R = kGroundRadius_m;
  const double rho2 = x_m * x_m + y_m * y_m;
  const double L = std::sqrt(rho2 + R * R);
  const double scale = (R + h_m) / L;
  return {x_m * scale, y_m * scale, (h_m * R - R * rho2 / (L + R)) / L};
}

// The local east-north-up frame at a world point (unit vectors). North is the world +y axis
// projected on the local horizontal plane; at the terrain centre the frame is the world axes.
struct LocalFrame {
  glm::dvec3 east, north, up;
};
inline LocalFrame local_frame(const glm::dvec3& p_world) {
  const glm::dvec3 u = up(p_world);
  glm::dvec3 n = glm::dvec3(0.0, 1.0, 0.0) - u.y * u;
  n = glm::normalize(n);
  return {glm::cross(n, u), n, u};
}

}  // namespace skyrender::earth
