// FrameRenderer's first pass, the ray cast (frame_renderer.h): primary rays in coherent 4x4
// packets, the ground sphere, occlusion rays. Kept apart from the shading pass so that each can be
// read (and optimised) on its own; both fill or read the same per-pixel buffers.
#include "core/render/frame_renderer.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "core/common/earth.h"

namespace skyrender {
namespace {

constexpr int kTile = 16;
constexpr int kPacket = 4;  // 4x4 rays per TerrainTracer batch

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void FrameRenderer::cast_tile(const PixelDirections& directions, const glm::dvec3& origin, int x0, int y0, int x1, int y1,
                              const glm::dvec3& sun_world, std::uint64_t& shadow_rays) {
  const double r0 = glm::length(origin - earth::centre());
  const glm::dvec3 up0 = (origin - earth::centre()) / r0;
  const glm::vec3 up0_f(up0);
  // Only rays below the observer's geometric horizon can meet the ground sphere; the margin
  // covers the float rounding of mu (a ray just above it is tested exactly, in double, and missed).
  const float mu_ground_max = static_cast<float>(earth::mu_horizon(r0)) + 1e-5f;
  const float ox = static_cast<float>(origin.x), oy = static_cast<float>(origin.y), oz = static_cast<float>(origin.z);
  for (int by = y0; by < y1; by += kPacket) {
    for (int bx = x0; bx < x1; bx += kPacket) {
      RayBatch rays;
      int px[RayBatch::kSize], py[RayBatch::kSize];
      rays.count = 0;
      const int nx = std::min(kPacket, x1 - bx);
      for (int y = by; y < std::min(by + kPacket, y1); ++y) {
        const int i0 = rays.count;
        if (nx == kPacket) {
          directions.row_of_4(bx, y, rays.dir_x + i0, rays.dir_y + i0, rays.dir_z + i0);
        } else {
          for (int k = 0; k < nx; ++k) {
            const glm::vec3 d = directions(bx + k, y);
            rays.dir_x[i0 + k] = d.x, rays.dir_y[i0 + k] = d.y, rays.dir_z[i0 + k] = d.z;
          }
        }
        for (int k = 0; k < nx; ++k) {
          const int i = rays.count++;
          px[i] = bx + k, py[i] = y;
          rays.org_x[i] = ox, rays.org_y[i] = oy, rays.org_z[i] = oz;
          rays.tnear[i] = 0.0f;
          rays.tfar[i] = std::numeric_limits<float>::infinity();
        }
      }
      HitBatch hits;
      if (tracer_) {
        tracer_->intersect(rays, hits);
      } else {
        for (int i = 0; i < rays.count; ++i) hits.hit[i] = false, hits.t[i] = std::numeric_limits<float>::infinity();
      }
      // The ground sphere, exactly (double precision): the terrain patch ends, the Earth does not.
      RayBatch shadow;
      shadow.count = 0;
      int shadow_pixel[RayBatch::kSize];
      for (int i = 0; i < rays.count; ++i) {
        const std::size_t p = static_cast<std::size_t>(py[i]) * width_ + px[i];
        double t = std::numeric_limits<double>::infinity();
        HitKind kind = HitKind::kSky;
        if (hits.hit[i]) t = hits.t[i], kind = HitKind::kTerrain;
        if (rays.dir_x[i] * up0_f.x + rays.dir_y[i] * up0_f.y + rays.dir_z[i] * up0_f.z < mu_ground_max) {
          const double t_ground = earth::distance_to_ground_m(r0, glm::dot(glm::dvec3(rays.dir_x[i], rays.dir_y[i], rays.dir_z[i]), up0));
          if (t_ground >= 0.0 && t_ground < t) t = t_ground, kind = HitKind::kGround;
        }
        kind_[p] = kind;
        t_[p] = kind == HitKind::kSky ? 0.0f : static_cast<float>(t);
        lit_[p] = 1;
        if (kind == HitKind::kSky || !shadows_ || !tracer_) continue;
        const glm::dvec3 hit = origin + t * glm::dvec3(rays.dir_x[i], rays.dir_y[i], rays.dir_z[i]);
        const glm::dvec3 up = earth::up(hit);
        if (glm::dot(up, sun_world) <= -0.2) { lit_[p] = 0; continue; }  // far below the horizon: no sun anyway
        // The occlusion ray starts half a metre above the surface to clear its own triangle
        // (float positions are good to about a centimetre within the 200 km patch).
        const glm::dvec3 o = hit + 0.5 * up;
        const int s = shadow.count++;
        shadow_pixel[s] = static_cast<int>(p);
        shadow.org_x[s] = static_cast<float>(o.x), shadow.org_y[s] = static_cast<float>(o.y), shadow.org_z[s] = static_cast<float>(o.z);
        shadow.dir_x[s] = static_cast<float>(sun_world.x), shadow.dir_y[s] = static_cast<float>(sun_world.y);
        shadow.dir_z[s] = static_cast<float>(sun_world.z);
        shadow.tnear[s] = 0.5f;
        shadow.tfar[s] = std::numeric_limits<float>::infinity();
      }
      if (shadow.count > 0) {
        bool occluded[RayBatch::kSize];
        tracer_->occluded(shadow, occluded);
        for (int s = 0; s < shadow.count; ++s) lit_[static_cast<std::size_t>(shadow_pixel[s])] = occluded[s] ? 0 : 1;
        shadow_rays += static_cast<std::uint64_t>(shadow.count);
      }
    }
  }
}

FrameTimes FrameRenderer::cast(const FrameSetup& setup) {
  FrameTimes times;
  const PixelDirections directions(PinholeCamera(setup.pose, setup.vertical_fov_deg, width_, height_));
  const int tiles_x = (width_ + kTile - 1) / kTile, tiles_y = (height_ + kTile - 1) / kTile;
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<std::uint64_t> shadow_rays{0};
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 1, 0, tiles_x, 1), [&](const tbb::blocked_range2d<int>& r) {
    std::uint64_t local = 0;
    for (int ty = r.rows().begin(); ty < r.rows().end(); ++ty)
      for (int tx = r.cols().begin(); tx < r.cols().end(); ++tx)
        cast_tile(directions, setup.pose.position_world, tx * kTile, ty * kTile, std::min((tx + 1) * kTile, width_),
                  std::min((ty + 1) * kTile, height_), setup.sun_world, local);
    shadow_rays += local;
  });
  times.raycast_ms = ms_since(t0);
  times.primary_rays = static_cast<std::uint64_t>(width_) * height_;
  times.shadow_rays = shadow_rays.load();
  return times;
}

}  // namespace skyrender
