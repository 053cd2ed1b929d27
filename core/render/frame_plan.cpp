#include "core/render/frame_plan.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/common/earth.h"

namespace skyrender {

FrameSetup make_frame_setup(const CameraPose& pose, double vertical_fov_deg, const SunDirection& sun) {
  FrameSetup setup;
  setup.pose = pose;
  setup.vertical_fov_deg = vertical_fov_deg;
  setup.sun_world = sun.world();
  const glm::dvec3 up = earth::up(pose.position_world);
  setup.conditions.observer_altitude_m = earth::altitude_m(pose.position_world);
  // Both vectors are unit length, but their rounded dot product can exceed 1 by an ulp with the
  // sun at the zenith, and acos of that is NaN.
  setup.conditions.sun_zenith_rad = std::acos(std::clamp(glm::dot(up, setup.sun_world), -1.0, 1.0));
  return setup;
}

}  // namespace skyrender
