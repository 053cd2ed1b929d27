#pragma once
// The pinhole camera and its pose in the world frame (core/common/earth.h).
#include <cmath>

#include <vector>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include <glm/vec3.hpp>

namespace skyrender {

struct CameraPose {
  glm::dvec3 position_world{0.0};
  glm::dvec3 right{1.0, 0.0, 0.0};    // unit vectors, right-handed: right x up = -forward
  glm::dvec3 up{0.0, 0.0, 1.0};
  glm::dvec3 forward{0.0, 1.0, 0.0};
};

class PinholeCamera {
 public:
  PinholeCamera(const CameraPose& pose, double vertical_fov_deg, int width, int height);

  // Unit direction through the point (px, py) of the image plane, in pixels from the top-left
  // corner (the centre of pixel (i, j) is (i + 0.5, j + 0.5)).
  glm::dvec3 direction(double px, double py) const {
    const double sx = (2.0 * px / width_ - 1.0) * half_width_;
    const double sy = (1.0 - 2.0 * py / height_) * half_height_;
    const glm::dvec3 d = pose_.forward + sx * pose_.right + sy * pose_.up;
    return d / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  }
  const CameraPose& pose() const { return pose_; }
  int width() const { return static_cast<int>(width_); }
  int height() const { return static_cast<int>(height_); }
  double half_width() const { return half_width_; }
  double half_height() const { return half_height_; }

 private:
  CameraPose pose_;
  double width_, height_;
  double half_width_, half_height_;  // tan of the half field of view, horizontally and vertically
};

// The unit directions of every pixel centre of a frame, made incrementally in float: the pinhole
// direction separates into a term of the row and a term of the column,
//   d(i, j) = normalize(col[i] + row[j]),  col[i] = sx(i + 1/2) right,  row[j] = forward + sy(j + 1/2) up,
// so a ray costs three adds and a reciprocal square root instead of PinholeCamera::direction's
// divisions in double. Float is enough: the direction's error is ~1e-7 rad, 6 cm at 600 km, and
// the renderer hands Embree float rays anyway. Both passes of a frame (ray cast, shade) read
// the same function, so they agree to the bit.
class PixelDirections {
 public:
  explicit PixelDirections(const PinholeCamera& camera);
  glm::vec3 operator()(int x, int y) const {
    const std::size_t i = static_cast<std::size_t>(x), j = static_cast<std::size_t>(y);
    const float dx = col_x_[i] + row_x_[j], dy = col_y_[i] + row_y_[j], dz = col_z_[i] + row_z_[j];
    const float inv = 1.0f / std::sqrt(dx * dx + dy * dy + dz * dz);
    return {dx * inv, dy * inv, dz * inv};
  }
  // The 4 directions of pixels (x .. x+3, y), x + 3 < width, into out_x/y/z[0..3]: the same
  // operations as operator() (so the same bits), written over lanes so that they vectorise (the
  // square root and division of one scalar ray were the ray-cast pass's hot spot).
  void row_of_4(int x, int y, float* out_x, float* out_y, float* out_z) const {
    const std::size_t i = static_cast<std::size_t>(x), j = static_cast<std::size_t>(y);
#if defined(__SSE2__)
    // SSE by hand: GCC's auto-vectorised loop moved every lane through the stack. sqrtps and
    // divps round exactly like sqrtss and divss, so the bits are operator()'s.
    const __m128 dx = _mm_add_ps(_mm_loadu_ps(&col_x_[i]), _mm_set1_ps(row_x_[j]));
    const __m128 dy = _mm_add_ps(_mm_loadu_ps(&col_y_[i]), _mm_set1_ps(row_y_[j]));
    const __m128 dz = _mm_add_ps(_mm_loadu_ps(&col_z_[i]), _mm_set1_ps(row_z_[j]));
    const __m128 n2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
    const __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), _mm_sqrt_ps(n2));
    _mm_storeu_ps(out_x, _mm_mul_ps(dx, inv));
    _mm_storeu_ps(out_y, _mm_mul_ps(dy, inv));
    _mm_storeu_ps(out_z, _mm_mul_ps(dz, inv));
#else
    float dx[4], dy[4], dz[4], inv[4];
    for (int k = 0; k < 4; ++k) {
      dx[k] = col_x_[i + k] + row_x_[j], dy[k] = col_y_[i + k] + row_y_[j], dz[k] = col_z_[i + k] + row_z_[j];
    }
    for (int k = 0; k < 4; ++k) inv[k] = 1.0f / std::sqrt(dx[k] * dx[k] + dy[k] * dy[k] + dz[k] * dz[k]);
    for (int k = 0; k < 4; ++k) out_x[k] = dx[k] * inv[k], out_y[k] = dy[k] * inv[k], out_z[k] = dz[k] * inv[k];
#endif
  }

 private:
  // Structure of arrays, so that four neighbouring columns are one vector load.
  std::vector<float> col_x_, col_y_, col_z_, row_x_, row_y_, row_z_;
};

}  // namespace skyrender
