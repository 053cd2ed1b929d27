// TerrainTracer against independent references: the analytic heights of the grid, and a
// brute-force double-precision intersection with every triangle of a small terrain.
#include "raytrace/terrain_tracer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <ostream>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <tbb/task_arena.h>

#include "core/common/earth.h"
#include "core/common/error.h"
#include "core/terrain/heightfield.h"

namespace skyrender {

// gtest names the parameter in failure messages with this.
void PrintTo(TerrainGeometryKind kind, std::ostream* os) {
  *os << (kind == TerrainGeometryKind::kGrid ? "kGrid" : "kTriangles");
}

namespace {

constexpr double kDegToRad = kPi / 180.0;

struct Ray {
  glm::dvec3 org, dir;
};

// Packs up to 16 rays into a batch (tnear 0, tfar +inf unless given).
RayBatch make_batch(const std::vector<Ray>& rays, std::size_t first, float tfar = std::numeric_limits<float>::infinity()) {
  RayBatch b;
  b.count = int(std::min<std::size_t>(RayBatch::kSize, rays.size() - first));
  for (int i = 0; i < b.count; ++i) {
    const Ray& r = rays[first + i];
    b.org_x[i] = float(r.org.x); b.org_y[i] = float(r.org.y); b.org_z[i] = float(r.org.z);
    b.dir_x[i] = float(r.dir.x); b.dir_y[i] = float(r.dir.y); b.dir_z[i] = float(r.dir.z);
    b.tnear[i] = 0.0f;
    b.tfar[i] = tfar;
  }
  return b;
}

// Hit distances of all rays (+inf on a miss), through the tracer in batches of 16.
std::vector<float> trace(const TerrainTracer& tracer, const std::vector<Ray>& rays) {
  std::vector<float> t;
  for (std::size_t first = 0; first < rays.size(); first += RayBatch::kSize) {
    const RayBatch b = make_batch(rays, first);
    HitBatch h;
    tracer.intersect(b, h);
    for (int i = 0; i < b.count; ++i) {
      EXPECT_EQ(h.hit[i], std::isfinite(h.t[i]));
      EXPECT_FALSE(std::isnan(h.t[i]));
      t.push_back(h.t[i]);
    }
  }
  return t;
}

// The float vertex the scene holds for sample (i, j), back in double.
glm::dvec3 vertex(const Heightfield& hf, int i, int j) {
  const glm::dvec3 p = hf.world_position((i - 0.5 * (hf.width - 1)) * hf.spacing_m,
                                         (j - 0.5 * (hf.height - 1)) * hf.spacing_m, hf.height_m[j * hf.width + i]);
  return {float(p.x), float(p.y), float(p.z)};
}

// Moeller-Trumbore in double, both faces: distance along a unit dir, or nullopt.
std::optional<double> hit_triangle(const Ray& r, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(r.dir, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-12) return std::nullopt;
  const glm::dvec3 s = r.org - a;
  const double u = glm::dot(s, p) / det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(r.dir, q) / det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = glm::dot(e2, q) / det;
  return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

// Closest hit over every triangle, with the split diagonal (i+1, j)-(i, j+1); +inf on a miss.
double brute_force(const Heightfield& hf, const Ray& r) {
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j + 1 < hf.height; ++j)
    for (int i = 0; i + 1 < hf.width; ++i) {
      const glm::dvec3 v0 = vertex(hf, i, j), v1 = vertex(hf, i + 1, j), v3 = vertex(hf, i, j + 1),
                       v2 = vertex(hf, i + 1, j + 1);
      for (const auto t : {hit_triangle(r, v0, v1, v3), hit_triangle(r, v2, v3, v1)})
        if (t && *t < best) best = *t;
    }
  return best;
}

Heightfield small_terrain() {
  FbmSettings s;
  s.seed = 5;
  s.size_m = 40e3;
  s.samples = 97;
  s.relief_m = 3000.0;
  s.base_wavelength_m = 15e3;
  return make_fbm_heightfield(s);
}

// A unit direction from local elevation and azimuth (from east, counter-clockwise) at a point.
// Map coordinates (m) of the highest sample of a heightfield.
std::pair<double, double> highest_sample_map_m(const Heightfield& hf) {
  const auto top = std::max_element(hf.height_m.begin(), hf.height_m.end()) - hf.height_m.begin();
  return {(top % hf.width - 0.5 * (hf.width - 1)) * hf.spacing_m, (top / hf.width - 0.5 * (hf.height - 1)) * hf.spacing_m};
}

glm::dvec3 direction(const glm::dvec3& at, double elevation_deg, double azimuth_deg) {
  const glm::dvec3 up = earth::up(at);
  const glm::dvec3 east = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), up));
  const glm::dvec3 north = glm::cross(up, east);
  const double e = elevation_deg * kDegToRad, a = azimuth_deg * kDegToRad;
  return glm::normalize(std::cos(e) * (std::cos(a) * east + std::sin(a) * north) + std::sin(e) * up);
}

// Float arithmetic on coordinates of ~1e4..1e5 m: a step of a few mm, amplified at most tenfold
// by a ray meeting a triangle at 6 degrees or more (all our non-grazing rays are steeper).
constexpr double kDistanceTolerance_m = 0.05;

class TerrainTracerKinds : public ::testing::TestWithParam<TerrainGeometryKind> {
 protected:
  static void SetUpTestSuite() { terrain_ = new Heightfield(small_terrain()); }
  static void TearDownTestSuite() { delete terrain_; terrain_ = nullptr; }
  static const Heightfield& terrain() { return *terrain_; }
  static Heightfield* terrain_;
};
Heightfield* TerrainTracerKinds::terrain_ = nullptr;

TEST_P(TerrainTracerKinds, RaysStraightDownHitAtTheGridHeight) {
  const Heightfield& hf = terrain();
  const auto tracer = TerrainTracer::create(hf, GetParam());
  std::mt19937 rng(1);
  const double half = 0.5 * hf.extent_x_m() - 1.0;
  std::uniform_real_distribution<double> xy(-half, half);
  const double start_alt_m = 5000.0;
  std::vector<Ray> rays;
  std::vector<glm::dvec2> points;
  for (int k = 0; k < 800; ++k) {
    const glm::dvec2 m(xy(rng), xy(rng));
    const glm::dvec3 org = hf.world_position(m.x, m.y, start_alt_m);
    rays.push_back({org, -earth::up(org)});  // the radial line: the map point stays the same
    points.push_back(m);
  }
  const std::vector<float> t = trace(*tracer, rays);
  double worst_bilinear_excess = 0.0;
  for (std::size_t k = 0; k < rays.size(); ++k) {
    ASSERT_TRUE(std::isfinite(t[k])) << k;
    const double hit_alt_m = start_alt_m - t[k];
    // The cell and the height of the triangle under the point (split (1,0)-(0,1)).
    const double u = points[k].x / hf.spacing_m + 0.5 * (hf.width - 1), v = points[k].y / hf.spacing_m + 0.5 * (hf.height - 1);
    const int i = int(u), j = int(v);
    const double fx = u - i, fy = v - j;
    const auto h = [&](int di, int dj) { return double(hf.height_m[(j + dj) * hf.width + i + di]); };
    const double h_triangle = fx + fy <= 1.0
                                  ? h(0, 0) + fx * (h(1, 0) - h(0, 0)) + fy * (h(0, 1) - h(0, 0))
                                  : h(1, 1) + (1 - fx) * (h(0, 1) - h(1, 1)) + (1 - fy) * (h(1, 0) - h(1, 1));
    // A triangle is flat in 3D while the sphere curves: over one cell the chord sags by at most
    // d^2 / (8 R), d the cell diagonal.
    const double d = hf.spacing_m * std::sqrt(2.0);
    const double sag_m = d * d / (8.0 * earth::kGroundRadius_m);
    EXPECT_NEAR(hit_alt_m, h_triangle, kDistanceTolerance_m + sag_m) << k;
    // Against the bilinear surface (height_at, which shading uses) the triangles differ by at
    // most a quarter of the cell's twist h00 - h10 - h01 + h11.
    const double twist = std::abs(h(0, 0) - h(1, 0) - h(0, 1) + h(1, 1));
    const double excess = std::abs(hit_alt_m - hf.height_at(points[k].x, points[k].y)) - twist / 4.0;
    worst_bilinear_excess = std::max(worst_bilinear_excess, excess);
  }
  EXPECT_LT(worst_bilinear_excess, kDistanceTolerance_m + 1e-3);
}

// Rays straight down through the grid's own vertices and the midpoints of its edges and
// diagonals, where neighbouring triangles meet: every one hits (no crack between triangles).
TEST_P(TerrainTracerKinds, RaysThroughVerticesAndEdgesHit) {
  const Heightfield& hf = terrain();
  const auto tracer = TerrainTracer::create(hf, GetParam());
  std::vector<Ray> rays;
  const double x0 = -0.5 * (hf.width - 1) * hf.spacing_m, y0 = -0.5 * (hf.height - 1) * hf.spacing_m;
  for (int j = 1; j + 1 < hf.height; j += 3)
    for (int i = 1; i + 1 < hf.width; i += 3)
      for (const auto& [fx, fy] : {std::pair{0.0, 0.0}, {0.5, 0.0}, {0.0, 0.5}, {0.5, 0.5}}) {
        const glm::dvec3 org = hf.world_position(x0 + (i + fx) * hf.spacing_m, y0 + (j + fy) * hf.spacing_m, 5000.0);
        rays.push_back({org, -earth::up(org)});
      }
  const std::vector<float> t = trace(*tracer, rays);
  int missed = 0;
  for (float d : t) missed += !std::isfinite(d);
  EXPECT_EQ(missed, 0) << "of " << rays.size() << " rays";
}

TEST_P(TerrainTracerKinds, RaysFrom30kmHitAtTheBruteForceDistance) {
  const Heightfield& hf = terrain();
  const auto tracer = TerrainTracer::create(hf, GetParam());
  std::vector<Ray> rays;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> xy(-15e3, 15e3), off(-20e3, 20e3);
  for (int k = 0; k < 48; ++k) {
    // From 30 km above some point, aimed at a terrain point up to ~28 km away horizontally.
    const glm::dvec2 target(xy(rng), xy(rng));
    const glm::dvec3 aim = hf.world_position(target.x, target.y, hf.height_at(target.x, target.y));
    const glm::dvec3 org = hf.world_position(target.x + off(rng), target.y + off(rng), 30e3);
    rays.push_back({org, glm::normalize(aim - org)});
  }
  const std::vector<float> t = trace(*tracer, rays);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const double expected = brute_force(hf, rays[k]);
    ASSERT_TRUE(std::isfinite(expected)) << k;  // every ray is aimed at the terrain
    EXPECT_NEAR(t[k], expected, kDistanceTolerance_m) << k;
  }
}

TEST_P(TerrainTracerKinds, RaysPointingUpMiss) {
  const Heightfield& hf = terrain();
  const auto tracer = TerrainTracer::create(hf, GetParam());
  std::vector<Ray> rays;
  for (const glm::dvec2 m : {glm::dvec2(0, 0), glm::dvec2(15e3, -12e3), glm::dvec2(-19e3, 19e3)}) {
    const glm::dvec3 org = hf.world_position(m.x, m.y, hf.max_height_m() + 10.0);
    for (double elevation : {0.05, 1.0, 10.0, 45.0, 90.0})
      for (double azimuth = 0; azimuth < 360; azimuth += 45) rays.push_back({org, direction(org, elevation, azimuth)});
  }
  for (float t : trace(*tracer, rays)) EXPECT_EQ(t, std::numeric_limits<float>::infinity());
}

TEST_P(TerrainTracerKinds, HorizontalRayAboveTheHighestPointMissesAndBelowItHits) {
  const Heightfield& hf = terrain();
  const auto tracer = TerrainTracer::create(hf, GetParam());
  const auto [top_x, top_y] = highest_sample_map_m(hf);
  const glm::dvec3 peak = hf.world_position(top_x, top_y, hf.max_height_m());
  std::vector<Ray> above, below;
  for (double azimuth = 0; azimuth < 360; azimuth += 22.5) {
    const glm::dvec3 org = hf.world_position(top_x, top_y, hf.max_height_m() + 1.0);
    above.push_back({org, direction(org, 0.0, azimuth)});
  }
  // 3 km from the peak, 30 m below its top, aimed horizontally (locally) at it: the ray rises
  // only d^2 / (2 R) = 0.7 m on the way, so it must run into the mountain.
  // (Starting on the grid, the ray is either above the ground and meets the slope before the
  // peak, or inside the mountain and meets it from below: either way within 3 km.)
  for (double azimuth = 0; azimuth < 360; azimuth += 45) {
    const glm::dvec3 d0 = direction(peak, 0.0, azimuth);
    if (!hf.contains(top_x + 3e3 * d0.x, top_y + 3e3 * d0.y)) continue;
    const glm::dvec3 org = hf.world_position(top_x + 3e3 * d0.x, top_y + 3e3 * d0.y, hf.max_height_m() - 30.0);
    const glm::dvec3 to_peak = peak - org;
    const glm::dvec3 up = earth::up(org);
    below.push_back({org, glm::normalize(to_peak - glm::dot(to_peak, up) * up)});
  }
  ASSERT_GE(below.size(), 3u);
  for (float t : trace(*tracer, above)) EXPECT_EQ(t, std::numeric_limits<float>::infinity());
  for (float t : trace(*tracer, below)) EXPECT_LT(t, 3.01e3);
}

// The tracer answers a packet that misses the terrain's bounding sphere (radius R_g + h_max) without
// Embree (terrain_tracer.cpp). The rays at risk of a wrong cull are those whose closest approach to
// the Earth's centre (perigee) lies just under the top of the sphere: a ray tangent to the Earth at
// a point just inside the mountain under its highest sample, coming from up to 200 km away (from
// above the mountain: the tangent rises D^2 / 2R), must hit it, no farther than that point.
TEST_P(TerrainTracerKinds, RaysWhosePerigeeIsJustInsideThePeakHitIt) {
  const Heightfield& hf = terrain();
  const auto tracer = TerrainTracer::create(hf, GetParam());
  const auto [top_x, top_y] = highest_sample_map_m(hf);
  std::vector<Ray> rays;
  std::vector<double> distance_m;
  for (double below_top_m : {0.3, 2.0}) {
    const glm::dvec3 perigee = hf.world_position(top_x, top_y, hf.max_height_m() - below_top_m);
    for (double away_m : {2e3, 20e3, 200e3})
      for (double azimuth = 0; azimuth < 360; azimuth += 45) {
        const glm::dvec3 tangent = direction(perigee, 0.0, azimuth);
        rays.push_back({perigee - away_m * tangent, tangent});
        distance_m.push_back(away_m);
      }
  }
  const std::vector<float> t = trace(*tracer, rays);
  for (std::size_t i = 0; i < rays.size(); ++i)
    EXPECT_LE(t[i], distance_m[i] + 1.0) << "ray " << i << ", " << distance_m[i] << " m from its perigee";
}

TEST_P(TerrainTracerKinds, GrazingAndHorizontalRaysFrom30kmStayFinite) {
  const Heightfield& hf = terrain();
  const auto tracer = TerrainTracer::create(hf, GetParam());
  // From 30 km the geometric horizon lies 5.6 degrees down and 620 km away, far beyond a 40 km
  // patch: horizontal rays and rays grazing the ground sphere miss.
  const glm::dvec3 org = hf.world_position(0.0, 0.0, 30e3);
  const double dip_deg = std::acos(earth::mu_horizon(earth::kGroundRadius_m + 30e3)) / kDegToRad - 90.0;
  ASSERT_NEAR(dip_deg, 5.6, 0.05);
  std::vector<Ray> rays;
  for (double elevation : {0.0, -1e-3, -dip_deg + 1e-3, -dip_deg, -dip_deg - 1e-3})
    for (double azimuth = 0; azimuth < 360; azimuth += 30) rays.push_back({org, direction(org, elevation, azimuth)});
  for (float t : trace(*tracer, rays)) EXPECT_EQ(t, std::numeric_limits<float>::infinity());
  // Rays grazing the terrain itself: from just above the highest point, slightly down, in all
  // directions; they may hit or miss but must agree with the brute force reference.
  const auto [top_x, top_y] = highest_sample_map_m(hf);
  const glm::dvec3 low_org = hf.world_position(top_x, top_y, hf.max_height_m() + 2.0);
  std::vector<Ray> grazing;
  for (double azimuth = 0; azimuth < 360; azimuth += 15) grazing.push_back({low_org, direction(low_org, -2.0, azimuth)});
  const std::vector<float> t = trace(*tracer, grazing);
  int hits = 0;
  for (std::size_t k = 0; k < grazing.size(); ++k) {
    const double expected = brute_force(hf, grazing[k]);
    EXPECT_EQ(std::isfinite(t[k]), std::isfinite(expected)) << k;
    // The float error grows as 1 / sin(incidence): about 30-fold for a ray 2 degrees down
    // meeting level ground (sloped ground facing the ray only makes the angle steeper).
    if (std::isfinite(expected)) {
      EXPECT_NEAR(t[k], expected, 30 * kDistanceTolerance_m) << k;
    }
    hits += std::isfinite(t[k]);
  }
  EXPECT_GT(hits, 0);
}

TEST_P(TerrainTracerKinds, OcclusionAgreesWithIntersect) {
  const Heightfield& hf = terrain();
  const auto tracer = TerrainTracer::create(hf, GetParam());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(-18e3, 18e3), elev(-30.0, 5.0), azim(0.0, 360.0), alt(100.0, 4000.0);
  std::vector<Ray> rays;
  for (int k = 0; k < 512; ++k) {
    const double x = xy(rng), y = xy(rng);
    const glm::dvec3 org = hf.world_position(x, y, hf.height_at(x, y) + alt(rng));
    rays.push_back({org, direction(org, elev(rng), azim(rng))});
  }
  const std::vector<float> t = trace(*tracer, rays);
  int hits = 0, misses = 0;
  for (std::size_t first = 0; first < rays.size(); first += RayBatch::kSize) {
    RayBatch unbounded = make_batch(rays, first), shorter = unbounded, longer = unbounded;
    for (int i = 0; i < unbounded.count; ++i) {
      const float ti = t[first + i];
      shorter.tfar[i] = std::isfinite(ti) ? ti * 0.999f : 1e6f;
      longer.tfar[i] = std::isfinite(ti) ? ti * 1.001f : 1e6f;
    }
    bool o_unbounded[16], o_shorter[16], o_longer[16];
    tracer->occluded(unbounded, o_unbounded);
    tracer->occluded(shorter, o_shorter);
    tracer->occluded(longer, o_longer);
    for (int i = 0; i < unbounded.count; ++i) {
      const bool hit = std::isfinite(t[first + i]);
      EXPECT_EQ(o_unbounded[i], hit);
      EXPECT_FALSE(o_shorter[i]);  // nothing before the closest hit
      EXPECT_EQ(o_longer[i], hit);
      hits += hit;
      misses += !hit;
    }
  }
  EXPECT_GT(hits, 50);  // both outcomes are exercised
  EXPECT_GT(misses, 50);
}

TEST_P(TerrainTracerKinds, PartialBatchesTraceOnlyTheirLanes) {
  const Heightfield& hf = terrain();
  const auto tracer = TerrainTracer::create(hf, GetParam());
  std::vector<Ray> rays;
  for (int k = 0; k < 16; ++k) {
    const glm::dvec3 org = hf.world_position(-15e3 + 2e3 * k, 0.0, 6000.0);
    rays.push_back({org, -earth::up(org)});
  }
  RayBatch full = make_batch(rays, 0);
  HitBatch all;
  tracer->intersect(full, all);
  RayBatch part = full;
  part.count = 5;
  HitBatch some;
  tracer->intersect(part, some);
  bool occ[16];
  tracer->occluded(part, occ);
  for (int i = 0; i < 16; ++i) {
    EXPECT_TRUE(all.hit[i]);
    EXPECT_EQ(some.hit[i], i < 5);
    EXPECT_EQ(occ[i], i < 5);
    EXPECT_EQ(some.t[i], i < 5 ? all.t[i] : std::numeric_limits<float>::infinity());
  }
  part.count = 0;
  tracer->intersect(part, some);
  for (int i = 0; i < 16; ++i) EXPECT_FALSE(some.hit[i]);
}

// The same batch as a RayHitPacket: the hits the renderer's ray-cast pass reads in place.
RayHitPacket packet_of(const RayBatch& b) {
  RayHitPacket p;
  for (int i = 0; i < RayHitPacket::kSize; ++i) {
    const bool used = i < b.count;
    p.org_x[i] = used ? b.org_x[i] : 0.0f, p.org_y[i] = used ? b.org_y[i] : 0.0f, p.org_z[i] = used ? b.org_z[i] : 0.0f;
    p.dir_x[i] = used ? b.dir_x[i] : 0.0f, p.dir_y[i] = used ? b.dir_y[i] : 0.0f, p.dir_z[i] = used ? b.dir_z[i] : 1.0f;
    p.tnear[i] = used ? b.tnear[i] : 0.0f, p.tfar[i] = used ? b.tfar[i] : 0.0f;
  }
  return p;
}

TEST_P(TerrainTracerKinds, PacketsInPlaceGiveTheBatchHitsBitForBit) {
  const Heightfield& hf = terrain();
  const auto tracer = TerrainTracer::create(hf, GetParam());
  // Rays from 4.5 km (inside the terrain's bounding sphere) and from 40 km looking up (every
  // packet misses the sphere and skips Embree), hits and misses mixed.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> xy(-18e3, 18e3), elev(-60.0, 10.0), azim(0.0, 360.0);
  std::vector<Ray> rays;
  for (int k = 0; k < 512; ++k) {
    const glm::dvec3 org = hf.world_position(xy(rng), xy(rng), k < 384 ? 4500.0 : 40e3);
    rays.push_back({org, direction(org, k < 384 ? elev(rng) : 5.0 + 0.1 * (k % 16), azim(rng))});
  }
  int hits = 0;
  for (std::size_t first = 0; first < rays.size(); first += RayBatch::kSize) {
    for (const int count : {16, 11, 1}) {
      RayBatch b = make_batch(rays, first);
      b.count = count;
      HitBatch h;
      tracer->intersect(b, h);
      RayHitPacket p = packet_of(b);
      p.geom_id[0] = 7;  // stale output from an earlier call must not survive
      tracer->intersect_packet(p, (1u << count) - 1u);
      for (int i = 0; i < RayHitPacket::kSize; ++i) {
        ASSERT_EQ(p.hit(i), h.hit[i]) << "ray " << first + i << " of " << count;
        if (!h.hit[i]) continue;
        std::uint32_t a, c;
        std::memcpy(&a, &p.tfar[i], 4), std::memcpy(&c, &h.t[i], 4);
        EXPECT_EQ(a, c) << "ray " << first + i;
        hits += count == 16;
      }
    }
  }
  EXPECT_GT(hits, 150);
  EXPECT_LT(hits, 384);
  // An empty mask traces nothing: every lane comes back a miss with its tfar untouched.
  RayHitPacket p = packet_of(make_batch(rays, 0));
  tracer->intersect_packet(p, 0u);
  for (int i = 0; i < RayHitPacket::kSize; ++i) {
    EXPECT_FALSE(p.hit(i));
    EXPECT_EQ(p.tfar[i], std::numeric_limits<float>::infinity());
  }
}

TEST_P(TerrainTracerKinds, StatsCountPrimitivesAndMemory) {
  const Heightfield& hf = terrain();
  const auto tracer = TerrainTracer::create(hf, GetParam());
  const TerrainTracerStats s = tracer->stats();
  const std::uint64_t cells = std::uint64_t(hf.width - 1) * (hf.height - 1);
  EXPECT_EQ(s.kind, GetParam());
  EXPECT_EQ(s.primitives, GetParam() == TerrainGeometryKind::kTriangles ? 2 * cells : cells);
  // At least the float3 vertex buffer, which Embree reports to its memory monitor.
  EXPECT_GE(s.memory_bytes, std::uint64_t(hf.width) * hf.height * 12);
  EXPECT_GE(s.peak_memory_bytes, s.memory_bytes);
  EXPECT_GE(s.build_ms, 0.0);
}

TEST_P(TerrainTracerKinds, HitsDoNotDependOnTheBuildThreadCount) {
  const Heightfield& hf = terrain();
  std::unique_ptr<TerrainTracer> one_thread;
  tbb::task_arena(1).execute([&] { one_thread = TerrainTracer::create(hf, GetParam()); });
  const auto default_threads = TerrainTracer::create(hf, GetParam());
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> xy(-18e3, 18e3), elev(-60.0, -2.0), azim(0.0, 360.0);
  std::vector<Ray> rays;
  for (int k = 0; k < 1024; ++k) {
    const glm::dvec3 org = hf.world_position(xy(rng), xy(rng), 4500.0);
    rays.push_back({org, direction(org, elev(rng), azim(rng))});
  }
  const std::vector<float> a = trace(*one_thread, rays), b = trace(*default_threads, rays);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
}

INSTANTIATE_TEST_SUITE_P(BothGeometries, TerrainTracerKinds,
                         ::testing::Values(TerrainGeometryKind::kTriangles, TerrainGeometryKind::kGrid),
                         [](const auto& info) { return info.param == TerrainGeometryKind::kGrid ? "Grid" : "Triangles"; });

TEST(TerrainTracer, TrianglesAndGridGiveTheSameHits) {
  const Heightfield hf = small_terrain();
  const auto triangles = TerrainTracer::create(hf, TerrainGeometryKind::kTriangles);
  const auto grid = TerrainTracer::create(hf, TerrainGeometryKind::kGrid);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> xy(-18e3, 18e3), elev(-70.0, 3.0), azim(0.0, 360.0), alt(50.0, 8000.0);
  std::vector<Ray> rays;
  for (int k = 0; k < 4096; ++k) {
    const double x = xy(rng), y = xy(rng);
    const glm::dvec3 org = hf.world_position(x, y, hf.height_at(x, y) + alt(rng));
    rays.push_back({org, direction(org, elev(rng), azim(rng))});
  }
  const std::vector<float> a = trace(*triangles, rays), b = trace(*grid, rays);
  int hits = 0, disagreements = 0;
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const bool both_miss = !std::isfinite(a[k]) && !std::isfinite(b[k]);
    // Rays that only skim a ridge may resolve either way in float; they are rare.
    const bool agree = both_miss || std::abs(a[k] - b[k]) <= kDistanceTolerance_m + 2e-6 * a[k];
    disagreements += !agree;
    hits += std::isfinite(a[k]);
  }
  EXPECT_LE(disagreements, 2);
  EXPECT_GT(hits, 1000);
}

TEST(TerrainTracer, GridsWiderThanEmbreesLimitAreSplitSeamlessly) {
  // 32769 samples along x exceed Embree's 32767-vertex grid: the scene uses two grids.
  Heightfield hf;
  hf.width = 32769;
  hf.height = 3;
  hf.spacing_m = 2.0;
  for (int j = 0; j < hf.height; ++j)
    for (int i = 0; i < hf.width; ++i) hf.height_m.push_back(float(100.0 + 20.0 * std::sin(i * 0.01) + 5.0 * j));
  const auto grid = TerrainTracer::create(hf, TerrainGeometryKind::kGrid);
  const auto triangles = TerrainTracer::create(hf, TerrainGeometryKind::kTriangles);
  std::vector<Ray> rays;
  const double seam_x = (32766 - 0.5 * (hf.width - 1)) * hf.spacing_m;
  for (int k = -8; k < 8; ++k) {
    const glm::dvec3 org = hf.world_position(seam_x + 0.37 * k, 0.7, 500.0);
    rays.push_back({org, -earth::up(org)});
  }
  const std::vector<float> a = trace(*grid, rays), b = trace(*triangles, rays);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    ASSERT_TRUE(std::isfinite(a[k])) << k;
    EXPECT_NEAR(a[k], b[k], kDistanceTolerance_m) << k;
  }
  EXPECT_EQ(grid->stats().primitives, std::uint64_t(hf.width - 1) * (hf.height - 1));
}

TEST(TerrainTracer, RejectsHeightfieldsThatMakeNoScene) {
  Heightfield one_sample;
  one_sample.width = one_sample.height = 1;
  one_sample.height_m = {0.0f};
  EXPECT_THROW(TerrainTracer::create(one_sample), InputError);
  Heightfield short_array = small_terrain();
  short_array.height_m.pop_back();
  EXPECT_THROW(TerrainTracer::create(short_array, TerrainGeometryKind::kGrid), InputError);
}

TEST(TerrainTracer, RejectsBatchCountsOutsideThePacket) {
  const auto tracer = TerrainTracer::create(small_terrain());
  RayBatch b = make_batch({{{0, 0, 5000}, {0, 0, -1}}}, 0);
  HitBatch h;
  bool occ[16];
  b.count = 17;
  EXPECT_THROW(tracer->intersect(b, h), std::invalid_argument);
  b.count = -1;
  EXPECT_THROW(tracer->occluded(b, occ), std::invalid_argument);
}

TEST(TerrainTracer, FlatTerrainHitsAtTheHeightStraightBelow) {
  Heightfield hf = small_terrain();
  hf.follow_curvature = false;
  const auto tracer = TerrainTracer::create(hf);
  std::vector<Ray> rays;
  for (int k = 0; k < 16; ++k) rays.push_back({{-17e3 + 2.1e3 * k, 3e3 - 300.0 * k, 5000.0}, {0, 0, -1}});
  const std::vector<float> t = trace(*tracer, rays);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const double expected = brute_force(hf, rays[k]);
    EXPECT_NEAR(t[k], expected, kDistanceTolerance_m) << k;
  }
}

}  // namespace
}  // namespace skyrender
