#pragma once
// The flight path: camera poses and sun positions at any time, from the scene's keyframes.
//
// Positions are interpolated in map coordinates (x, y, altitude) with a cubic Hermite spline whose
// tangents are the non-uniform Catmull-Rom ones, m_k = (p_{k+1} - p_{k-1}) / (t_{k+1} - t_{k-1})
// (one-sided at the ends): the path passes through every keyframe and is C1 in time.
// Orientations: when every keyframe gives a look-at target, the target follows the same spline and
// the camera looks at it each frame (smooth); otherwise each keyframe's orientation becomes a
// quaternion and consecutive keyframes are joined by slerp (constant angular speed).
// The sun's zenith and azimuth are interpolated linearly in time (shortest way in azimuth).
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "core/scene/scene.h"
#include "core/scene/camera.h"

namespace skyrender {

struct SunDirection {
  double zenith_deg = 0.0;
  double azimuth_deg = 0.0;  // clockwise from north, in the world (terrain-centre) frame
  glm::dvec3 world() const;  // unit vector toward the sun
};

class FlightPath {
 public:
  explicit FlightPath(const FlightSettings& flight, const SunSettings& sun);

  // Map coordinates (x, y, altitude) of the camera at time t (clamped to the keyframe range).
  glm::dvec3 position_map_m(double t_s) const;
  CameraPose pose(double t_s) const;
  SunDirection sun(double t_s) const;

 private:
  glm::dvec3 spline(const std::vector<glm::dvec3>& points, double t_s) const;

  std::vector<double> times_s_;
  std::vector<glm::dvec3> positions_;
  std::vector<glm::dvec3> targets_;   // all keyframes have look-at targets, or empty
  std::vector<glm::dquat> rotations_; // per keyframe (used when targets_ is empty)
  std::vector<SunKeyframe> sun_;
};

// The camera basis looking from `position_world` toward `target_world`, level (no roll) with
// respect to the local vertical; straight up or down falls back to north as the up hint.
CameraPose look_at(const glm::dvec3& position_world, const glm::dvec3& target_world);
// The camera basis for heading/pitch/roll (degrees) in the local frame at `position_world`.
CameraPose from_angles(const glm::dvec3& position_world, double heading_deg, double pitch_deg, double roll_deg);

}  // namespace skyrender
