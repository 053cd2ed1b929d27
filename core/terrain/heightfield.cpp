// The geometry of a Heightfield: map <-> world mapping, bilinear sampling, normals, albedo.
#include "core/terrain/heightfield.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/common/earth.h"

namespace skyrender {
namespace {

// A map point in grid units: the cell (i0, j0) whose lower-left sample is below the point and
// the fractions (fx, fy) in [0, 1] inside it. The point is clamped to the grid first.
struct GridCell {
  int i0 = 0, j0 = 0;
  double fx = 0.0, fy = 0.0;
};

GridCell locate(const Heightfield& hf, double x_m, double y_m) {
  // A NaN coordinate is no map point; the centre keeps every result finite.
  if (std::isnan(x_m)) x_m = 0.0;
  if (std::isnan(y_m)) y_m = 0.0;
  // Inverse of x = (i - (width-1)/2) * spacing (heightfield.h).
  const double u = std::clamp(x_m / hf.spacing_m + 0.5 * (hf.width - 1), 0.0, double(hf.width - 1));
  const double v = std::clamp(y_m / hf.spacing_m + 0.5 * (hf.height - 1), 0.0, double(hf.height - 1));
  GridCell c;
  // The last cell owns the far edge, so that i0 + 1 is always a sample.
  c.i0 = std::min(int(u), hf.width - 2);
  c.j0 = std::min(int(v), hf.height - 2);
  c.fx = u - c.i0;
  c.fy = v - c.j0;
  return c;
}

// Whether the grid has at least one cell and a height per sample: the sampling functions answer
// a harmless constant otherwise instead of reading outside the arrays.
bool has_cells(const Heightfield& hf) {
  return hf.width >= 2 && hf.height >= 2 && hf.height_m.size() == std::size_t(hf.width) * hf.height;
}

template <typename T>
T bilinear(const T& v00, const T& v10, const T& v01, const T& v11, double fx, double fy) {
  const float ax = float(fx), ay = float(fy);
  return (v00 * (1.0f - ax) + v10 * ax) * (1.0f - ay) + (v01 * (1.0f - ax) + v11 * ax) * ay;
}

double bilinear(double v00, double v10, double v01, double v11, double fx, double fy) {
  return (v00 * (1.0 - fx) + v10 * fx) * (1.0 - fy) + (v01 * (1.0 - fx) + v11 * fx) * fy;
}

}  // namespace

float Heightfield::min_height_m() const {
  return height_m.empty() ? 0.0f : *std::min_element(height_m.begin(), height_m.end());
}

float Heightfield::max_height_m() const {
  return height_m.empty() ? 0.0f : *std::max_element(height_m.begin(), height_m.end());
}

// Gnomonic mapping (heightfield.h, earth::map_to_world) on a curved terrain; flat otherwise.
glm::dvec3 Heightfield::world_position(double x_m, double y_m, double h_m) const {
  if (!follow_curvature) return {x_m, y_m, h_m};
  return earth::map_to_world(x_m, y_m, h_m);
}

// Inverse gnomonic mapping: x = R_g p.x / (p.z + R_g), y = R_g p.y / (p.z + R_g).
glm::dvec2 Heightfield::map_coordinates(const glm::dvec3& p_world) const {
  if (!follow_curvature) return {p_world.x, p_world.y};
  const double R = earth::kGroundRadius_m;
  const double zc = p_world.z + R;  // height above the Earth's centre plane; > 0 on the patch
  if (!(zc > 0.0)) return {0.0, 0.0};  // the far hemisphere has no map point; keep it finite
  return {R * p_world.x / zc, R * p_world.y / zc};
}

double Heightfield::height_at(double x_m, double y_m) const {
  if (!has_cells(*this)) return 0.0;
  const GridCell c = locate(*this, x_m, y_m);
  const auto h = [&](int i, int j) { return double(height_m[std::size_t(j) * width + i]); };
  return bilinear(h(c.i0, c.j0), h(c.i0 + 1, c.j0), h(c.i0, c.j0 + 1), h(c.i0 + 1, c.j0 + 1), c.fx, c.fy);
}

glm::dvec3 Heightfield::normal_at(double x_m, double y_m) const {
  if (!has_cells(*this)) return follow_curvature ? earth::up(world_position(x_m, y_m, 0.0)) : glm::dvec3(0, 0, 1);
  const GridCell c = locate(*this, x_m, y_m);
  // dh/dx and dh/dy at sample (i, j) by central differences (one-sided at the edges), m/m.
  const auto h = [&](int i, int j) { return double(height_m[std::size_t(j) * width + i]); };
  const bool cached = gradient_cache.size() == height_m.size();
  const auto gradient = [&](int i, int j) {
    if (cached) return glm::dvec2(gradient_cache[std::size_t(j) * width + i]);
    const int il = std::max(i - 1, 0), ir = std::min(i + 1, width - 1);
    const int jd = std::max(j - 1, 0), ju = std::min(j + 1, height - 1);
    return glm::dvec2((h(ir, j) - h(il, j)) / ((ir - il) * spacing_m),
                      (h(i, ju) - h(i, jd)) / ((ju - jd) * spacing_m));
  };
  const glm::dvec2 g00 = gradient(c.i0, c.j0), g10 = gradient(c.i0 + 1, c.j0);
  const glm::dvec2 g01 = gradient(c.i0, c.j0 + 1), g11 = gradient(c.i0 + 1, c.j0 + 1);
  const double hx = bilinear(g00.x, g10.x, g01.x, g11.x, c.fx, c.fy);
  const double hy = bilinear(g00.y, g10.y, g01.y, g11.y, c.fx, c.fy);

  if (!follow_curvature) return glm::normalize(glm::dvec3(-hx, -hy, 1.0));

  // The surface S(x, y) = C + (R_g + h) n(x, y), n = v / |v|, v = (x, y, R_g). Its tangents are
  //   dS/dx = h_x n + (R_g + h) dn/dx,  dn/dx = (e_x - n (x / L)) / L  (and likewise for y),
  // and the normal is their cross product.
  const double R = earth::kGroundRadius_m;
  const double xc = std::clamp(x_m, -0.5 * extent_x_m(), 0.5 * extent_x_m());
  const double yc = std::clamp(y_m, -0.5 * extent_y_m(), 0.5 * extent_y_m());
  // The height at the clamped point: the same cell as c (clamping only moves points off the grid
  // onto its edge, where locate() clamps too).
  const double hc = bilinear(h(c.i0, c.j0), h(c.i0 + 1, c.j0), h(c.i0, c.j0 + 1), h(c.i0 + 1, c.j0 + 1), c.fx, c.fy);
  const glm::dvec3 v(xc, yc, R);
  const double L = glm::length(v);
  const glm::dvec3 n = v / L;
  const glm::dvec3 dn_dx = (glm::dvec3(1, 0, 0) - n * (xc / L)) / L;
  const glm::dvec3 dn_dy = (glm::dvec3(0, 1, 0) - n * (yc / L)) / L;
  const glm::dvec3 tx = hx * n + (R + hc) * dn_dx;
  const glm::dvec3 ty = hy * n + (R + hc) * dn_dy;
  return glm::normalize(glm::cross(tx, ty));
}

void Heightfield::cache_gradients() {
  gradient_cache.clear();
  if (!has_cells(*this)) return;
  gradient_cache.resize(height_m.size());
  const auto h = [&](int i, int j) { return double(height_m[std::size_t(j) * width + i]); };
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const int il = std::max(i - 1, 0), ir = std::min(i + 1, width - 1);
      const int jd = std::max(j - 1, 0), ju = std::min(j + 1, height - 1);
      gradient_cache[std::size_t(j) * width + i] = glm::vec2(float((h(ir, j) - h(il, j)) / ((ir - il) * spacing_m)),
                                                             float((h(i, ju) - h(i, jd)) / ((ju - jd) * spacing_m)));
    }
  }
}

void Heightfield::cache_shading() {
  normal_cache.clear();
  if (!has_cells(*this)) return;
  normal_cache.resize(height_m.size());
  shading_inv_spacing = static_cast<float>(1.0 / spacing_m);
  shading_half_width = static_cast<float>(0.5 * (width - 1));
  shading_half_height = static_cast<float>(0.5 * (height - 1));
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const double x = (i - 0.5 * (width - 1)) * spacing_m, y = (j - 0.5 * (height - 1)) * spacing_m;
      const std::size_t k = std::size_t(j) * width + i;
      // Scaled to a unit vertical component: (-h_x, -h_y, 1) on a flat patch, so that the
      // normalised bilinear blend is the normal of the blended gradient (normal_at's) there.
      const glm::dvec3 n = normal_at(x, y);
      const glm::dvec3 up = follow_curvature ? earth::up(world_position(x, y, 0.0)) : glm::dvec3(0, 0, 1);
      normal_cache[k] = glm::vec3(n / glm::dot(n, up));
    }
}

Rgb Heightfield::albedo_at(double x_m, double y_m) const {
  if (!has_cells(*this) || albedo.size() != height_m.size()) return default_albedo;
  const GridCell c = locate(*this, x_m, y_m);
  const auto a = [&](int i, int j) { return albedo[std::size_t(j) * width + i]; };
  return bilinear(a(c.i0, c.j0), a(c.i0 + 1, c.j0), a(c.i0, c.j0 + 1), a(c.i0 + 1, c.j0 + 1), c.fx, c.fy);
}

bool Heightfield::contains(double x_m, double y_m) const {
  return std::abs(x_m) <= 0.5 * extent_x_m() && std::abs(y_m) <= 0.5 * extent_y_m();
}

}  // namespace skyrender
