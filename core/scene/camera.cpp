#include "core/scene/camera.h"
#include "core/common/math_constants.h"

#include <cmath>

namespace skyrender {

PinholeCamera::PinholeCamera(const CameraPose& pose, double vertical_fov_deg, int width, int height)
    : pose_(pose), width_(width), height_(height) {
  const double half_fov_rad = 0.5 * vertical_fov_deg * kPi / 180.0;
  half_height_ = std::tan(half_fov_rad);
  half_width_ = half_height_ * static_cast<double>(width) / static_cast<double>(height);
}

PixelDirections::PixelDirections(const PinholeCamera& camera) {
  const CameraPose& p = camera.pose();
  const double w = camera.width(), h = camera.height();
  // The sums in double, rounded once: col[i] + row[j] then differs from the double direction of
  // PinholeCamera::direction by a few float ulps.
  for (int i = 0; i < camera.width(); ++i) {
    const double sx = (2.0 * (i + 0.5) / w - 1.0) * camera.half_width();
    col_x_.push_back(static_cast<float>(sx * p.right.x));
    col_y_.push_back(static_cast<float>(sx * p.right.y));
    col_z_.push_back(static_cast<float>(sx * p.right.z));
  }
  for (int j = 0; j < camera.height(); ++j) {
    const double sy = (1.0 - 2.0 * (j + 0.5) / h) * camera.half_height();
    row_x_.push_back(static_cast<float>(p.forward.x + sy * p.up.x));
    row_y_.push_back(static_cast<float>(p.forward.y + sy * p.up.y));
    row_z_.push_back(static_cast<float>(p.forward.z + sy * p.up.z));
  }
}

}  // namespace skyrender
