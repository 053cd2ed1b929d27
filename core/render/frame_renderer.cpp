#include "core/render/frame_renderer.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <algorithm>
#include <limits>

#include <glm/geometric.hpp>

#include "core/common/earth.h"
#include "core/common/float4.h"
#include "core/common/stopwatch.h"
#include "core/render/hit_geometry.h"

namespace skyrender {
namespace {

constexpr int kTile = 16;

// One pixel of the layers that were asked for (the others are empty).
void set_aovs(FrameAovs& a, std::size_t p, float depth_m, const Rgb& transmittance, const Rgb& inscatter, const Rgb& object, HitKind kind) {
  if (!a.depth_m.empty()) a.depth_m[p] = depth_m;
  if (!a.transmittance.empty()) a.transmittance[p] = transmittance;
  if (!a.inscatter.empty()) a.inscatter[p] = inscatter;
  if (!a.object.empty()) a.object[p] = object;
  if (!a.hit.empty()) a.hit[p] = static_cast<std::uint8_t>(kind);
}

}  // namespace

SunFrame make_sun_frame(const glm::dvec3& observer_world, const glm::dvec3& sun_world) {
  SunFrame f;
  f.z = earth::up(observer_world);
  glm::dvec3 h = sun_world - glm::dot(sun_world, f.z) * f.z;
  // The sun at the zenith has no azimuth: any horizontal x will do; take the local east.
  if (glm::length(h) < 1e-12) h = earth::local_frame(observer_world).east;
  f.x = glm::normalize(h);
  f.y = glm::cross(f.z, f.x);
  return f;
}

FrameRenderer::FrameRenderer(int width, int height, const Heightfield* terrain, const TerrainTracer* tracer,
                             const Lighting& lighting, bool shadows, Rgb ground_albedo)
    : width_(width), height_(height), terrain_(terrain), tracer_(tracer), lighting_(lighting), shadows_(shadows),
      ground_albedo_(ground_albedo), t_(static_cast<std::size_t>(width) * height), kind_(t_.size()), lit_(t_.size()) {}

void FrameRenderer::shade_tile(const PixelDirections& directions, const glm::dvec3& origin, const SunFrame& frame,
                               const glm::dvec3& sun_world, const AtmosphereModel& model, int x0, int y0, int x1, int y1,
                               FrameImage& image, std::uint64_t& nonfinite) const {
  // The tile's pixels split into two batches, the sky and the objects (terrain or ground), each
  // answered by the model in one call (atmosphere_model.h, ViewBatch). Views in the sun frame in
  // float: the directions are float already, and so is the stored pixel.
  const glm::vec3 fx(frame.x), fy(frame.y), fz(frame.z);
  const bool aovs = image.aovs.any();
  ViewBatch sky, object;
  int sky_pixel[ViewBatch::kCapacity], object_pixel[ViewBatch::kCapacity];
  // The objects' world directions and hit distances, for their hit points (hit_geometry.h).
  alignas(32) float obj_x[ViewBatch::kCapacity], obj_y[ViewBatch::kCapacity], obj_z[ViewBatch::kCapacity], obj_t[ViewBatch::kCapacity];
  static_assert(kTile * kTile <= ViewBatch::kCapacity, "a tile must fit one batch");
  // Four pixels of a row at a time: their directions (PixelDirections::row_of_4, the bits of
  // operator()) and the sun-frame rotation on Float4 lanes (the same float operations in the same
  // order as one pixel's), then each to its batch.
  const Float4 fxx(fx.x), fxy(fx.y), fxz(fx.z), fyx(fy.x), fyy(fy.y), fyz(fy.z), fzx(fz.x), fzy(fz.y), fzz(fz.z);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; x += 4) {
      alignas(16) float wx[4], wy[4], wz[4], sx[4], sy[4], sz[4];
      const int n = std::min(4, x1 - x);
      if (n == 4) {
        directions.row_of_4(x, y, wx, wy, wz);
      } else {
        for (int k = 0; k < n; ++k) {
          const glm::vec3 d = directions(x + k, y);
          wx[k] = d.x, wy[k] = d.y, wz[k] = d.z;
        }
        for (int k = n; k < 4; ++k) wx[k] = wx[0], wy[k] = wy[0], wz[k] = wz[0];
      }
      const Float4 dx = Float4::load(wx), dy = Float4::load(wy), dz = Float4::load(wz);
      (fxx * dx + fxy * dy + fxz * dz).store(sx);
      (fyx * dx + fyy * dy + fyz * dz).store(sy);
      (fzx * dx + fzy * dy + fzz * dz).store(sz);
      for (int k = 0; k < n; ++k) {
        const std::size_t p = static_cast<std::size_t>(y) * width_ + x + k;
        if (kind_[p] == HitKind::kSky) {
          sky_pixel[sky.count] = static_cast<int>(p);
          sky.push(sx[k], sy[k], sz[k], 0.0f);
        } else {
          object_pixel[object.count] = static_cast<int>(p);
          obj_x[object.count] = wx[k], obj_y[object.count] = wy[k], obj_z[object.count] = wz[k], obj_t[object.count] = t_[p];
          object.push(sx[k], sy[k], sz[k], t_[p]);
        }
      }
    }
  }
  RgbBatch radiance;
  if (sky.count > 0) {
    sky.pad();
    model.sky_radiance_batch(sky, radiance);
    for (int i = 0; i < sky.count; ++i) {
      const Rgb l = radiance.at(i);
      if (is_finite(l)) image.pixels[sky_pixel[i]] = l; else image.pixels[sky_pixel[i]] = Rgb(0.0f), ++nonfinite;
      // The sky as a layer stack: nothing behind it (object 0, transmittance 0), the whole
      // radiance in-scattered, so that beauty = object * transmittance + inscatter here too.
      if (aovs) set_aovs(image.aovs, sky_pixel[i], std::numeric_limits<float>::infinity(), Rgb(0.0f), image.pixels[sky_pixel[i]],
                         Rgb(0.0f), HitKind::kSky);
    }
  }
  if (object.count == 0) return;
  object.pad();
  RgbBatch transmittance;
  model.segment_batch(object, transmittance, radiance);

  // The objects' lighting on lanes: hit geometry (hit_geometry.h), the shading normal and albedo
  // read per point, then Lighting::radiance_lanes. A terrain without the shading cache (tests of
  // the exact normals) is lit point by point in double instead.
  const bool cached = terrain_ && terrain_->has_shading_cache();
  const int padded = object.padded_count();
  for (int i = object.count; i < padded; ++i)  // the padding repeats the last point
    obj_x[i] = obj_x[object.count - 1], obj_y[i] = obj_y[object.count - 1], obj_z[i] = obj_z[object.count - 1],
    obj_t[i] = obj_t[object.count - 1];
  SurfaceLanes surface;
  surface.count = object.count;
  alignas(32) float map_x[ViewBatch::kCapacity], map_y[ViewBatch::kCapacity];
  hit_geometry_lanes(make_hit_geometry_frame(origin, !terrain_ || terrain_->follow_curvature), obj_x, obj_y, obj_z, obj_t, padded,
                     surface, map_x, map_y);
  for (int i = 0; i < padded; ++i) {
    const std::size_t p = static_cast<std::size_t>(object_pixel[std::min(i, object.count - 1)]);
    glm::vec3 normal(surface.up_x[i], surface.up_y[i], surface.up_z[i]);
    Rgb albedo = ground_albedo_;
    if (kind_[p] == HitKind::kTerrain && cached) terrain_->shading_blend_at(map_x[i], map_y[i], normal, albedo);
    surface.normal_x[i] = normal.x, surface.normal_y[i] = normal.y, surface.normal_z[i] = normal.z;
    surface.albedo_r[i] = albedo.r, surface.albedo_g[i] = albedo.g, surface.albedo_b[i] = albedo.b;
    surface.sun_visible[i] = lit_[p] != 0 ? 1.0f : 0.0f;
  }
  normalise_normals_lanes(surface, padded);
  alignas(32) float l0_r[ViewBatch::kCapacity], l0_g[ViewBatch::kCapacity], l0_b[ViewBatch::kCapacity];
  lighting_.radiance_lanes(surface, glm::vec3(sun_world), l0_r, l0_g, l0_b);

  for (int i = 0; i < object.count; ++i) {
    const std::size_t p = static_cast<std::size_t>(object_pixel[i]);
    Rgb l0{l0_r[i], l0_g[i], l0_b[i]};
    if (!cached && kind_[p] == HitKind::kTerrain) {
      SurfacePoint s;
      s.position_world = origin + static_cast<double>(t_[p]) * glm::dvec3(obj_x[i], obj_y[i], obj_z[i]);
      s.sun_visible = lit_[p] != 0;
      const glm::dvec2 m = terrain_->map_coordinates(s.position_world);
      s.normal_world = terrain_->normal_at(m.x, m.y);
      s.albedo = terrain_->albedo_at(m.x, m.y);
      l0 = lighting_.radiance(s, sun_world);
    }
    const Rgb l = l0 * transmittance.at(i) + radiance.at(i);
    // A finite sum has finite terms (an infinite or NaN term, even times 0, is not finite).
    const bool finite = is_finite(l);
    if (finite) image.pixels[p] = l; else image.pixels[p] = Rgb(0.0f), ++nonfinite;
    // The layers hold the very values of the sum above (no second evaluation); a non-finite pixel
    // is black in every layer, the identity kept.
    if (aovs) set_aovs(image.aovs, p, t_[p], finite ? transmittance.at(i) : Rgb(0.0f), finite ? radiance.at(i) : Rgb(0.0f),
                       finite ? l0 : Rgb(0.0f), kind_[p]);
  }
}

FrameTimes FrameRenderer::render(const FrameSetup& setup, AtmosphereModel& model, FrameImage& image) {
  if (image.width != width_ || image.height != height_) image = FrameImage(width_, height_);
  // Layers asked for (non-empty) are sized to the frame; the others stay unallocated.
  const std::size_t n = image.pixels.size();
  FrameAovs& a = image.aovs;
  if (!a.depth_m.empty()) a.depth_m.resize(n);
  if (!a.transmittance.empty()) a.transmittance.resize(n);
  if (!a.inscatter.empty()) a.inscatter.resize(n);
  if (!a.object.empty()) a.object.resize(n);
  if (!a.hit.empty()) a.hit.resize(n);
  FrameTimes times = cast(setup);

  const Stopwatch t0;
  const PixelDirections directions(PinholeCamera(setup.pose, setup.vertical_fov_deg, width_, height_));
  const int tiles_x = (width_ + kTile - 1) / kTile, tiles_y = (height_ + kTile - 1) / kTile;
  const SunFrame frame = make_sun_frame(setup.pose.position_world, setup.sun_world);
  model.prepare(setup.conditions);
  std::atomic<std::uint64_t> nonfinite{0};
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 1, 0, tiles_x, 1), [&](const tbb::blocked_range2d<int>& r) {
    std::uint64_t local = 0;
    for (int ty = r.rows().begin(); ty < r.rows().end(); ++ty)
      for (int tx = r.cols().begin(); tx < r.cols().end(); ++tx)
        shade_tile(directions, setup.pose.position_world, frame, setup.sun_world, model, tx * kTile, ty * kTile,
                   std::min((tx + 1) * kTile, width_), std::min((ty + 1) * kTile, height_), image, local);
    nonfinite += local;
  });
  times.nonfinite_pixels = nonfinite.load();
  times.shade_ms = t0.elapsed_ms();
  return times;
}

}  // namespace skyrender
