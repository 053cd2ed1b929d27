// Heightfield geometry and the fBm terrain.
#include "core/terrain/heightfield.h"

#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <tbb/global_control.h>

#include "core/common/earth.h"
#include "core/common/error.h"

namespace skyrender {
namespace {

// A small terrain for the tests that need many of them (the default one is tested once).
FbmSettings small_settings(std::uint64_t seed) {
  FbmSettings s;
  s.seed = seed;
  s.size_m = 20e3;
  s.samples = 129;
  s.relief_m = 1500.0;
  s.base_wavelength_m = 8e3;
  return s;
}

bool same_bytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(FbmTerrain, SameSeedGivesTheSameBytes) {
  const Heightfield a = make_fbm_heightfield(small_settings(7));
  const Heightfield b = make_fbm_heightfield(small_settings(7));
  EXPECT_TRUE(same_bytes(a.height_m, b.height_m));
}

TEST(FbmTerrain, DifferentSeedGivesDifferentHeights) {
  const Heightfield a = make_fbm_heightfield(small_settings(7));
  const Heightfield b = make_fbm_heightfield(small_settings(8));
  ASSERT_EQ(a.height_m.size(), b.height_m.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < a.height_m.size(); ++k) differing += a.height_m[k] != b.height_m[k];
  // Unrelated terrains share a height only by chance (at the rescaled extremes at most).
  EXPECT_GT(differing, a.height_m.size() * 99 / 100);
}

TEST(FbmTerrain, BytesDoNotDependOnTheThreadCount) {
  std::vector<float> one_thread;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one_thread = make_fbm_heightfield(small_settings(3)).height_m;
  }
  EXPECT_TRUE(same_bytes(one_thread, make_fbm_heightfield(small_settings(3)).height_m));
}

TEST(FbmTerrain, DefaultTerrainHasTheAskedSizeAndRelief) {
  const FbmSettings s;
  const Heightfield hf = make_fbm_heightfield(s);
  EXPECT_EQ(hf.width, 1025);
  EXPECT_EQ(hf.height, 1025);
  EXPECT_EQ(hf.height_m.size(), std::size_t(1025) * 1025);
  EXPECT_DOUBLE_EQ(hf.extent_x_m(), 200e3);
  EXPECT_DOUBLE_EQ(hf.extent_y_m(), 200e3);
  EXPECT_NEAR(hf.max_height_m() - hf.min_height_m(), 3000.0, 1e-3);
  EXPECT_NEAR(hf.min_height_m(), s.lowest_height_m, 1e-3);
  EXPECT_GT(hf.min_height_m(), 0.0f);
  EXPECT_LT(hf.min_height_m(), 100.0f);  // "a few tens of metres above 0"
}

TEST(FbmTerrain, DefaultTerrainHasBigMountainsAndValleys) {
  // In 20 km windows (a tenth of the side): mountains are windows whose local relief exceeds
  // 1 km, plains and broad valleys windows under 500 m. The default terrain must have plenty of
  // both: not a noise carpet, not one single hill.
  const Heightfield hf = make_fbm_heightfield(FbmSettings{});
  const int window = 102, n = hf.width;
  int windows = 0, mountains = 0, plains = 0;
  for (int j0 = 0; j0 + window < n; j0 += window) {
    for (int i0 = 0; i0 + window < n; i0 += window) {
      float lo = 1e9f, hi = -1e9f;
      for (int j = j0; j < j0 + window; ++j)
        for (int i = i0; i < i0 + window; ++i) {
          lo = std::min(lo, hf.height_m[j * n + i]);
          hi = std::max(hi, hf.height_m[j * n + i]);
        }
      ++windows;
      mountains += (hi - lo) > 1000.0f;
      plains += (hi - lo) < 500.0f;
    }
  }
  EXPECT_GT(mountains, windows / 5);
  EXPECT_GT(plains, windows / 20);
  // Neighbouring samples stay continuous (slope below 60 degrees everywhere).
  float steepest = 0.0f;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
      steepest = std::max(steepest, std::abs(hf.height_m[j * n + i + 1] - hf.height_m[j * n + i]));
  EXPECT_LT(steepest / hf.spacing_m, std::tan(60.0 * kPi / 180.0));
}

TEST(FbmTerrain, RejectsSettingsThatMakeNoTerrain) {
  FbmSettings s = small_settings(1);
  s.samples = 1;
  EXPECT_THROW(make_fbm_heightfield(s), InputError);
  s = small_settings(1);
  s.size_m = -1.0;
  EXPECT_THROW(make_fbm_heightfield(s), InputError);
  s = small_settings(1);
  s.relief_m = std::nan("");
  EXPECT_THROW(make_fbm_heightfield(s), InputError);
}

TEST(Heightfield, WorldPositionHasAltitudeHAndInvertsToTheMapPoint) {
  Heightfield hf = make_fbm_heightfield(small_settings(1));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(-100e3, 100e3), h(-500.0, 30e3);
  for (int k = 0; k < 1000; ++k) {
    const double x = xy(rng), y = xy(rng), alt = h(rng);
    const glm::dvec3 p = hf.world_position(x, y, alt);
    EXPECT_NEAR(earth::altitude_m(p), alt, 1e-6);
    const glm::dvec2 m = hf.map_coordinates(p);
    EXPECT_NEAR(m.x, x, 1e-6);
    EXPECT_NEAR(m.y, y, 1e-6);
  }
  // The centre of the map is the world origin, +z up.
  const glm::dvec3 top = hf.world_position(0.0, 0.0, 123.0);
  EXPECT_EQ(top, glm::dvec3(0.0, 0.0, 123.0));
  // Far from the centre the ground drops below the tangent plane by about d^2 / (2 R).
  const glm::dvec3 edge = hf.world_position(100e3, 0.0, 0.0);
  EXPECT_NEAR(edge.z, -100e3 * 100e3 / (2.0 * earth::kGroundRadius_m), 1.0);
}

TEST(Heightfield, FlatTerrainMapsToThePlane) {
  Heightfield hf = make_fbm_heightfield(small_settings(1));
  hf.follow_curvature = false;
  EXPECT_EQ(hf.world_position(5e3, -3e3, 250.0), glm::dvec3(5e3, -3e3, 250.0));
  EXPECT_EQ(hf.map_coordinates({5e3, -3e3, 250.0}), glm::dvec2(5e3, -3e3));
}

// A heightfield of the plane h = a x + b y + c, which bilinear interpolation reproduces exactly.
Heightfield plane(double a, double b, double c, int n = 9, double spacing_m = 100.0) {
  Heightfield hf;
  hf.width = hf.height = n;
  hf.spacing_m = spacing_m;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i - 0.5 * (n - 1)) * spacing_m, y = (j - 0.5 * (n - 1)) * spacing_m;
      hf.height_m.push_back(float(a * x + b * y + c));
    }
  return hf;
}

TEST(Heightfield, HeightAtInterpolatesAndClampsToTheEdge) {
  const Heightfield hf = plane(0.1, -0.05, 500.0);
  EXPECT_NEAR(hf.height_at(0.0, 0.0), 500.0, 1e-3);
  EXPECT_NEAR(hf.height_at(123.0, -77.0), 500.0 + 12.3 + 3.85, 1e-3);
  // Outside the grid the edge value holds: x clamps to 400 m.
  EXPECT_NEAR(hf.height_at(1000.0, 0.0), 540.0, 1e-3);
  EXPECT_TRUE(std::isfinite(hf.height_at(std::nan(""), 0.0)));
  // Between samples of a non-linear field the value is the bilinear blend of the four corners.
  Heightfield bump = plane(0, 0, 0, 3);
  bump.height_m[4] = 100.0f;  // centre sample
  EXPECT_NEAR(bump.height_at(50.0, 50.0), 25.0, 1e-4);
}

TEST(Heightfield, NormalOfAPlaneIsItsGradientNormal) {
  Heightfield hf = plane(0.2, -0.1, 100.0);
  hf.follow_curvature = false;
  const glm::dvec3 expected = glm::normalize(glm::dvec3(-0.2, 0.1, 1.0));
  const glm::dvec3 n = hf.normal_at(37.0, -120.0);
  EXPECT_NEAR(glm::dot(n, expected), 1.0, 1e-9);
  // On the curved Earth the same slope at the map centre tilts the same way (to h/R ~ 1e-5).
  hf.follow_curvature = true;
  EXPECT_NEAR(glm::dot(hf.normal_at(0.0, 0.0), expected), 1.0, 1e-6);
}

TEST(Heightfield, NormalOfLevelGroundIsTheLocalUpOfTheCurvedEarth) {
  // Level ground far from the centre: its normal is the radial up there, not +z.
  const Heightfield hf = plane(0.0, 0.0, 800.0, 5, 50e3);  // 200 km square
  for (const glm::dvec2 xy : {glm::dvec2(90e3, 0.0), glm::dvec2(-60e3, 75e3), glm::dvec2(0.0, 0.0)}) {
    const glm::dvec3 up = earth::up(hf.world_position(xy.x, xy.y, 800.0));
    EXPECT_NEAR(glm::dot(hf.normal_at(xy.x, xy.y), up), 1.0, 1e-12);
  }
  EXPECT_LT(hf.normal_at(90e3, 0.0).z, 0.99999);  // and that is not +z
}

TEST(Heightfield, AlbedoIsTheDefaultOrTheBilinearTexture) {
  Heightfield hf = plane(0, 0, 0, 2, 100.0);
  EXPECT_EQ(hf.albedo_at(10.0, 10.0), hf.default_albedo);
  hf.albedo = {Rgb(0.0f), Rgb(1.0f), Rgb(0.0f), Rgb(1.0f)};  // dark west column, bright east
  EXPECT_NEAR(hf.albedo_at(0.0, 0.0).g, 0.5f, 1e-6f);
  EXPECT_NEAR(hf.albedo_at(25.0, -40.0).r, 0.75f, 1e-6f);
}

TEST(Heightfield, DegenerateGridsAnswerFiniteValues) {
  Heightfield empty;  // no samples at all: nothing may be read out of the arrays
  EXPECT_EQ(empty.height_at(10.0, 10.0), 0.0);
  EXPECT_NEAR(glm::dot(empty.normal_at(1e3, 0.0), earth::up(empty.world_position(1e3, 0.0, 0.0))), 1.0, 1e-12);
  EXPECT_EQ(empty.albedo_at(0.0, 0.0), empty.default_albedo);
  Heightfield wrong_albedo = plane(0, 0, 0, 3);
  wrong_albedo.albedo = {Rgb(1.0f)};  // not one per sample
  EXPECT_EQ(wrong_albedo.albedo_at(0.0, 0.0), wrong_albedo.default_albedo);
}

TEST(Heightfield, ContainsTheGridOnly) {
  const Heightfield hf = plane(0, 0, 0, 9, 100.0);  // 800 m square
  EXPECT_TRUE(hf.contains(0.0, 0.0));
  EXPECT_TRUE(hf.contains(400.0, -400.0));
  EXPECT_FALSE(hf.contains(400.5, 0.0));
  EXPECT_FALSE(hf.contains(0.0, -401.0));
}

}  // namespace
}  // namespace skyrender

namespace skyrender {
namespace {

// The renderer's per-sample shading cache: normals within 0.1 degree of normal_at() anywhere on
// the grid (between samples too), albedo the texture's bilinear value.
TEST(HeightfieldShading, CachedNormalsAndAlbedoAgreeWithTheExactOnes) {
  Heightfield hf = make_fbm_heightfield(small_settings(11));
  hf.albedo.assign(hf.height_m.size(), Rgb(0.0f));
  for (std::size_t k = 0; k < hf.albedo.size(); ++k) hf.albedo[k] = Rgb(0.05f + 0.001f * (k % 200), 0.1f, 0.2f - 0.0005f * (k % 300));
  hf.cache_shading();
  ASSERT_TRUE(hf.has_shading_cache());
  double worst_deg = 0.0, worst_albedo = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const double x = (std::fmod(k * 0.6180339887, 1.0) - 0.5) * hf.extent_x_m() * 1.02;  // a little beyond the edges too
    const double y = (std::fmod(k * 0.7548776662, 1.0) - 0.5) * hf.extent_y_m() * 1.02;
    glm::vec3 n;
    Rgb a;
    hf.shading_blend_at(static_cast<float>(x), static_cast<float>(y), n, a);
    n = glm::normalize(n);
    const glm::dvec3 e = hf.normal_at(x, y);
    worst_deg = std::max(worst_deg, std::acos(std::min(1.0, glm::dot(glm::dvec3(n), e))) * 180.0 / 3.141592653589793);
    const Rgb ea = hf.albedo_at(x, y);
    worst_albedo = std::max({worst_albedo, double(std::abs(a.r - ea.r)), double(std::abs(a.g - ea.g)), double(std::abs(a.b - ea.b))});
  }
  EXPECT_LT(worst_deg, 0.1);
  EXPECT_LT(worst_albedo, 1e-5);
}

}  // namespace
}  // namespace skyrender
