#pragma once
// Heightfield: the terrain as a regular grid of heights on the curved Earth.
//
// Map coordinates (x_m, y_m) are metres in the tangent plane at the terrain centre (x east,
// y north). Sample (i, j) sits at x = (i - (width-1)/2) * spacing_m, y = (j - (height-1)/2) *
// spacing_m. A map point with height h is placed on the sphere by the gnomonic mapping
//   p_world = C + (R_g + h) * normalize(x, y, R_g),   C = (0, 0, -R_g)
// so that its altitude above the ground sphere is exactly h (core/common/earth.h). The inverse is
//   x = R_g * p.x / (p.z + R_g),  y = R_g * p.y / (p.z + R_g).
// Plain CPU data, no Embree types: the renderer reads albedo and normals from it.
#include <cstdint>
#include <string>
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/common/rgb.h"

namespace skyrender {

struct Heightfield {
  int width = 0;   // samples along x
  int height = 0;  // samples along y
  double spacing_m = 1.0;
  std::vector<float> height_m;  // width * height, row-major (j * width + i)
  std::vector<Rgb> albedo;      // empty, or width * height linear reflectances in [0, 1]
  // Optional cache of the height gradient (dh/dx, dh/dy in m/m) at every sample, filled by
  // cache_gradients(): normal_at() then reads 4 samples instead of 16 (it is called per pixel).
  std::vector<glm::vec2> gradient_cache;
  void cache_gradients();
  // Per-sample shading data for the renderer, filled by cache_shading() (after the heights and the
  // albedo are final): the shading normal normal_at() gives at each sample (world frame, float,
  // 12 bytes a sample), scaled to a unit component along the local vertical. shading_blend_at()
  // blends them and the albedo texture bilinearly in float: 4 + 4 reads and no curvature algebra per pixel.
  std::vector<glm::vec3> normal_cache;
  float shading_inv_spacing = 0.0f, shading_half_width = 0.0f, shading_half_height = 0.0f;  // shading_blend_at's grid, in float
  void cache_shading();
  bool has_shading_cache() const { return !normal_cache.empty() && normal_cache.size() == height_m.size(); }
  // The bilinear blend of the sample normals (unnormalised: the renderer normalises a tile's normals
  // on lanes, core/render/hit_geometry.h) and of the albedo at a map point, clamped to the edge, in
  // float. Requires has_shading_cache().
  void shading_blend_at(float x_m, float y_m, glm::vec3& normal_sum, Rgb& albedo_out) const {
    const float u = std::clamp(x_m * shading_inv_spacing + shading_half_width, 0.0f, float(width - 1));
    const float v = std::clamp(y_m * shading_inv_spacing + shading_half_height, 0.0f, float(height - 1));
    const int i0 = std::min(int(u), width - 2), j0 = std::min(int(v), height - 2);
    const float fx = u - float(i0), fy = v - float(j0);
    const float w00 = (1.0f - fx) * (1.0f - fy), w10 = fx * (1.0f - fy), w01 = (1.0f - fx) * fy, w11 = fx * fy;
    const std::size_t k = std::size_t(j0) * width + i0;
    normal_sum = normal_cache[k] * w00 + normal_cache[k + 1] * w10 + normal_cache[k + width] * w01 + normal_cache[k + width + 1] * w11;
    if (albedo.size() != height_m.size()) {
      albedo_out = default_albedo;
      return;
    }
    albedo_out = albedo[k] * w00 + albedo[k + 1] * w10 + albedo[k + width] * w01 + albedo[k + width + 1] * w11;
  }
  Rgb default_albedo{0.12f, 0.13f, 0.08f};
  bool follow_curvature = true;  // false: flat terrain (for tests of the flat limit only)

  double extent_x_m() const { return (width - 1) * spacing_m; }
  double extent_y_m() const { return (height - 1) * spacing_m; }
  float min_height_m() const;
  float max_height_m() const;

  // World position of sample (i, j) and of any map point.
  glm::dvec3 world_position(double x_m, double y_m, double h_m) const;
  // Map coordinates of a world point (inverse of world_position, ignoring the height).
  glm::dvec2 map_coordinates(const glm::dvec3& p_world) const;

  // Bilinearly interpolated height (m) at a map point, clamped to the edge.
  double height_at(double x_m, double y_m) const;
  // Smooth shading normal (world frame) at a map point: from the height gradient (central
  // differences at the samples, interpolated bilinearly so the normal is continuous across
  // cells), applied to the tangent vectors of the curved surface at that point.
  glm::dvec3 normal_at(double x_m, double y_m) const;
  // Albedo at a map point (bilinear when a texture is present, else default_albedo).
  Rgb albedo_at(double x_m, double y_m) const;
  // Whether a map point lies on the grid.
  bool contains(double x_m, double y_m) const;
};

// The embedded default terrain: fractional Brownian motion of gradient noise (ridged mountain
// ranges over rolling lowland, fbm_terrain.cpp), seeded and deterministic (the same seed gives
// the same bytes on every machine and thread count).
// Octaves whose wavelength is below two sample spacings (the Nyquist limit of the grid) are
// skipped: they would only alias into noise. Throws InputError on settings that cannot make a
// terrain (fewer than 2 samples, non-positive sizes).
struct FbmSettings {
  std::uint64_t seed = 1;
  double size_m = 200e3;     // square side
  int samples = 1025;        // per side
  double relief_m = 3000.0;  // highest point above the lowest
  int octaves = 10;
  double base_wavelength_m = 40e3;  // of the first (largest) octave
  double persistence = 0.5;
  double lowest_height_m = 30.0;  // height of the lowest sample (valley floors stay above 0)
};
Heightfield make_fbm_heightfield(const FbmSettings& settings);

// A heightmap file through OIIO: 16-bit PNG (0..65535 -> 0..height_scale_m), or a float TIFF/EXR
// (value * height_scale_m), plus height_offset_m in both cases. One channel. The image's top row
// is the north edge (largest y). Optional albedo texture (1, 3 or 4 channels, alpha ignored;
// sRGB-encoded if 8/16-bit, linear if float; resampled bilinearly to the heightmap grid).
// Throws InputError naming the file on any problem.
struct HeightmapSettings {
  std::string file;
  double metres_per_texel = 30.0;
  double height_scale_m = 1.0;
  double height_offset_m = 0.0;
  std::string albedo_file;  // empty: none
};
Heightfield load_heightmap(const HeightmapSettings& settings);

}  // namespace skyrender
