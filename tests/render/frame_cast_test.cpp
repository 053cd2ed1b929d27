// FrameRenderer::cast (core/render/frame_cast.cpp) against a straightforward reference: the same
// 4x4 blocks of rays through TerrainTracer::intersect (RayBatch in, HitBatch out), then one ray at
// a time: terrain if Embree hit, the ground sphere in double (earth::distance_to_ground_m) if it is
// nearer, else sky. The pass's packets, masks and 4-lane SIMD must give the same kinds and the
// same distances to the bit, on frames with terrain, ground-sphere and sky pixels, rays that
// graze the horizon, and frame sizes that leave partial blocks.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include <glm/geometric.hpp>
#include <tbb/global_control.h>

#include "core/common/earth.h"
#include "core/render/frame_renderer.h"
#include "core/scene/flight_path.h"
#include "core/terrain/heightfield.h"
#include "raytrace/terrain_tracer.h"

namespace skyrender {
namespace {

struct Reference {
  std::vector<HitKind> kind;
  std::vector<float> t_m;
};

// The ray-cast pass as it was written before it was made fast: 16x16 tiles, 4x4 blocks in each,
// the used pixels of a block packed row by row into the first lanes of a RayBatch.
Reference reference_cast(const TerrainTracer* tracer, const FrameSetup& setup, int width, int height) {
  const PixelDirections directions(PinholeCamera(setup.pose, setup.vertical_fov_deg, width, height));
  const glm::dvec3 o = setup.pose.position_world;
  const double r0 = glm::length(o - earth::centre());
  const glm::dvec3 up0 = (o - earth::centre()) / r0;
  const glm::vec3 up0_f(up0);
  const float mu_ground_max = static_cast<float>(earth::mu_horizon(r0)) + 1e-5f;
  Reference ref;
  ref.kind.assign(static_cast<std::size_t>(width) * height, HitKind::kSky);
  ref.t_m.assign(ref.kind.size(), -1.0f);
  for (int ty = 0; ty < height; ty += 16)
    for (int tx = 0; tx < width; tx += 16)
      for (int by = ty; by < std::min(ty + 16, height); by += 4)
        for (int bx = tx; bx < std::min(tx + 16, width); bx += 4) {
          RayBatch rays;
          int px[16], py[16];
          rays.count = 0;
          for (int y = by; y < std::min({by + 4, ty + 16, height}); ++y)
            for (int x = bx; x < std::min({bx + 4, tx + 16, width}); ++x) {
              const int i = rays.count++;
              const glm::vec3 d = directions(x, y);
              px[i] = x, py[i] = y;
              rays.org_x[i] = float(o.x), rays.org_y[i] = float(o.y), rays.org_z[i] = float(o.z);
              rays.dir_x[i] = d.x, rays.dir_y[i] = d.y, rays.dir_z[i] = d.z;
              rays.tnear[i] = 0.0f, rays.tfar[i] = std::numeric_limits<float>::infinity();
            }
          HitBatch hits;
          if (tracer) {
            tracer->intersect(rays, hits);
          } else {
            for (int i = 0; i < 16; ++i) hits.hit[i] = false, hits.t[i] = std::numeric_limits<float>::infinity();
          }
          for (int i = 0; i < rays.count; ++i) {
            double t = std::numeric_limits<double>::infinity();
            HitKind kind = HitKind::kSky;
            if (hits.hit[i]) t = hits.t[i], kind = HitKind::kTerrain;
            if (rays.dir_x[i] * up0_f.x + rays.dir_y[i] * up0_f.y + rays.dir_z[i] * up0_f.z < mu_ground_max) {
              const double t_ground =
                  earth::distance_to_ground_m(r0, glm::dot(glm::dvec3(rays.dir_x[i], rays.dir_y[i], rays.dir_z[i]), up0));
              if (t_ground >= 0.0 && t_ground < t) t = t_ground, kind = HitKind::kGround;
            }
            const std::size_t p = static_cast<std::size_t>(py[i]) * width + px[i];
            ref.kind[p] = kind;
            ref.t_m[p] = kind == HitKind::kSky ? 0.0f : static_cast<float>(t);
          }
        }
  return ref;
}

struct Counts {
  int terrain = 0, ground = 0, sky = 0, grazing = 0;
};

// Casts the frame and compares every pixel with the reference, bit for bit.
Counts expect_same_as_reference(const Heightfield* terrain, const TerrainTracer* tracer, const FrameSetup& setup, int width,
                                int height) {
  const Lighting lighting([](double, double) { return Spectrum(1.0); }, [](double, double) { return Spectrum(0.0); });
  FrameRenderer renderer(width, height, terrain, tracer, lighting, false, Rgb(0.1f));
  renderer.cast(setup);
  const Reference ref = reference_cast(tracer, setup, width, height);
  const PixelDirections directions(PinholeCamera(setup.pose, setup.vertical_fov_deg, width, height));
  const double r0 = earth::altitude_m(setup.pose.position_world) + earth::kGroundRadius_m;
  const double mu_h = earth::mu_horizon(r0);
  const glm::dvec3 up0 = earth::up(setup.pose.position_world);
  Counts n;
  int mismatches = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * width + x;
      const HitKind kind = renderer.hit_kinds()[p];
      const float t = renderer.hit_distances_m()[p];
      std::uint32_t bits, ref_bits;
      std::memcpy(&bits, &t, 4), std::memcpy(&ref_bits, &ref.t_m[p], 4);
      if (kind != ref.kind[p] || bits != ref_bits) {
        if (++mismatches <= 5)
          ADD_FAILURE() << "pixel (" << x << ", " << y << "): kind " << int(kind) << " t " << t << " m, reference kind "
                        << int(ref.kind[p]) << " t " << ref.t_m[p] << " m";
      }
      n.terrain += kind == HitKind::kTerrain, n.ground += kind == HitKind::kGround, n.sky += kind == HitKind::kSky;
      const double mu = glm::dot(glm::dvec3(directions(x, y)), up0);
      n.grazing += std::abs(mu - mu_h) < 2e-5;
    }
  EXPECT_EQ(mismatches, 0);
  return n;
}

Heightfield small_terrain() {
  FbmSettings fbm;
  fbm.samples = 129;
  fbm.size_m = 40e3;
  fbm.relief_m = 2000.0;
  return make_fbm_heightfield(fbm);
}

FrameSetup setup_at(const glm::dvec3& position, double heading_deg, double pitch_deg, double fov_deg) {
  FrameSetup s;
  s.pose = from_angles(position, heading_deg, pitch_deg, 0.0);
  s.vertical_fov_deg = fov_deg;
  return s;
}

// Pitch of the geometric horizon seen from altitude h (negative: below the local horizontal).
double horizon_pitch_deg(double altitude_m) {
  return std::asin(earth::mu_horizon(earth::kGroundRadius_m + altitude_m)) * 180.0 / kPi;
}

TEST(FrameCast, LowViewOverThePatchMatchesTheReference) {
  const Heightfield terrain = small_terrain();
  const auto tracer = TerrainTracer::create(terrain);
  // 2.5 km up at the patch's south edge looking north, a little down: near terrain at the
  // bottom, the patch's far edge, the ground sphere beyond it out to the horizon, then sky.
  const FrameSetup setup = setup_at(earth::map_to_world(0.0, -19e3, 2500.0), 0.0, -3.0, 20.0);
  for (const auto& [w, h] : {std::pair{128, 72}, std::pair{98, 66}, std::pair{7, 5}}) {
    SCOPED_TRACE(testing::Message() << w << "x" << h);
    const Counts n = expect_same_as_reference(&terrain, tracer.get(), setup, w, h);
    if (w >= 98) {
      EXPECT_GT(n.terrain, w * h / 10);
      EXPECT_GT(n.ground, w * h / 100);
      EXPECT_GT(n.sky, w * h / 10);
    }
  }
}

TEST(FrameCast, RaysGrazingTheHorizonMatchTheReference) {
  const Heightfield terrain = small_terrain();
  const auto tracer = TerrainTracer::create(terrain);
  // From 20 km a 0.05 deg field of view centred on the geometric horizon: every ray is within
  // 4e-4 of the tangent, hundreds within the 1e-5 margin of the float horizon test, where the
  // ground sphere's root is ill-conditioned and the double computation decides.
  for (const double heading_deg : {0.0, 180.0}) {  // toward the patch, and away from it
    SCOPED_TRACE(testing::Message() << "heading " << heading_deg);
    const FrameSetup setup = setup_at(earth::map_to_world(0.0, -25e3, 20e3), heading_deg, horizon_pitch_deg(20e3), 0.05);
    const Counts n = expect_same_as_reference(&terrain, tracer.get(), setup, 160, 90);
    EXPECT_GT(n.grazing, 200);
    EXPECT_GT(n.ground, 1000);
    EXPECT_GT(n.sky, 1000);
  }
}

TEST(FrameCast, HighViewWithCulledPacketsMatchesTheReference) {
  const Heightfield terrain = small_terrain();
  const auto tracer = TerrainTracer::create(terrain);
  // From 12 km, above every peak: the sky half's packets miss the terrain's bounding sphere and
  // skip Embree; the patch, the ground beyond it and the sky are all in view.
  const FrameSetup setup = setup_at(earth::map_to_world(0.0, -30e3, 12e3), 0.0, -10.0, 40.0);
  const Counts n = expect_same_as_reference(&terrain, tracer.get(), setup, 96, 54);
  EXPECT_GT(n.terrain, 200);
  EXPECT_GT(n.ground, 200);
  EXPECT_GT(n.sky, 200);
}

TEST(FrameCast, ObserverJustAboveTheGroundSphereMatchesTheReference) {
  const Heightfield terrain = small_terrain();
  const auto tracer = TerrainTracer::create(terrain);
  // Off the patch (it ends at y = -20 km), metres or centimetres above the ground sphere, looking
  // at the patch: the ground's distance bound h / -mu that lets the pass skip the root for near
  // terrain is tiny here, and the root itself is the cancelling -r mu - sqrt(disc).
  for (const double h : {2.0, 0.05}) {
    SCOPED_TRACE(testing::Message() << "altitude " << h << " m");
    const FrameSetup setup = setup_at(earth::map_to_world(0.0, -25e3, h), 0.0, horizon_pitch_deg(h), 2.0);
    const Counts n = expect_same_as_reference(&terrain, tracer.get(), setup, 96, 54);
    EXPECT_GT(n.terrain, 100);
    EXPECT_GT(n.ground, 100);
    EXPECT_GT(n.sky, 100);
  }
}

TEST(FrameCast, SkyOnlySceneMatchesTheReference) {
  const FrameSetup setup = setup_at(glm::dvec3(0.0, 0.0, 3000.0), 0.0, -5.0, 30.0);
  const Counts n = expect_same_as_reference(nullptr, nullptr, setup, 98, 54);
  EXPECT_EQ(n.terrain, 0);
  EXPECT_GT(n.ground, 500);
  EXPECT_GT(n.sky, 500);
}

TEST(FrameCast, BitsDoNotDependOnTheThreadCount) {
  const Heightfield terrain = small_terrain();
  const auto tracer = TerrainTracer::create(terrain);
  const Lighting lighting([](double, double) { return Spectrum(1.0); }, [](double, double) { return Spectrum(0.0); });
  const FrameSetup setup = setup_at(earth::map_to_world(0.0, -19e3, 2500.0), 0.0, -3.0, 20.0);
  FrameRenderer a(130, 70, &terrain, tracer.get(), lighting, true, Rgb(0.1f)), b(130, 70, &terrain, tracer.get(), lighting, true, Rgb(0.1f));
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    a.cast(setup);
  }
  b.cast(setup);
  EXPECT_TRUE(a.hit_kinds() == b.hit_kinds());
  EXPECT_EQ(std::memcmp(a.hit_distances_m().data(), b.hit_distances_m().data(), a.hit_distances_m().size() * sizeof(float)), 0);
}

}  // namespace
}  // namespace skyrender
