// The batch forms of every model (AtmosphereModel::sky_radiance_batch, segment_batch: what the
// renderer calls) against the per-direction forms (what `sky`, `bench` and the physics tests call):
// the same answers to float precision, over altitudes, suns, turbidities, all view directions and
// path lengths from 0 to infinite; finite everywhere, the horizon included; and a lane's answer
// independent of the other lanes of its batch (the bytes of a frame must not depend on how its
// pixels were grouped).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/common/earth.h"
#include "core/sky/model_registry.h"

namespace skyrender {
namespace {

constexpr double kDeg = kPi / 180.0;

struct View {
  float x, y, z;
};

// Views every ~3.7 deg of zenith and 23 deg of azimuth, plus the grazing ones, as the renderer's
// float unit vectors.
std::vector<View> views() {
  std::vector<View> v;
  auto add = [&](double zenith_deg, double azimuth_deg) {
    const double t = zenith_deg * kDeg, p = azimuth_deg * kDeg;
    const glm::vec3 d = glm::normalize(glm::vec3(glm::dvec3(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t))));
    v.push_back({d.x, d.y, d.z});
  };
  for (double zen = 0.0; zen <= 180.0; zen += 3.7)
    for (double az = 0.0; az < 360.0; az += 23.0) add(zen, az);
  for (double zen : {89.0, 89.9, 89.99, 89.999, 90.0, 90.001, 90.01, 90.1, 90.5, 91.0, 92.0, 94.0, 96.0, 100.0})
    for (double az : {0.0, 90.0, 180.0}) add(zen, az);
  return v;
}

struct Case {
  std::string model;
  double altitude_m, sun_zenith_deg, turbidity;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  for (const char* m : {"none", "hoffman-preetham", "nielsen", "preetham", "thesis", "hosek-wilkie", "cie-clear", "cie-overcast"})
    for (double h : {0.0, 1500.0, 12000.0, 30000.0})
      for (double sz : {0.0, 45.0, 85.0, 89.5, 93.0})
        for (double t : {2.0, 6.0, 10.0}) c.push_back({m, h, sz, t});
  return c;
}

std::unique_ptr<AtmosphereModel> prepared(const Case& c, bool& refused) {
  ModelBuildOptions options;
  options.atmosphere.turbidity = c.turbidity;
  auto model = make_model(c.model, options);
  SkyConditions s;
  s.observer_altitude_m = c.altitude_m;
  s.sun_zenith_rad = c.sun_zenith_deg * kDeg;
  refused = model->refuse(s).has_value();
  if (!refused) model->prepare(s);
  return model;
}

// |a - b| within 2e-4 of b, or within 1e-6 of the largest value of that quantity in the case (a
// dark channel next to a bright one is compared at the bright one's scale).
bool close(float a, float b, float scale) { return std::abs(a - b) <= 2e-4f * std::abs(b) + 1e-6f * scale; }

bool near_horizon(float mu, double altitude_m) {
  const double r = earth::kGroundRadius_m + altitude_m;
  const double mu_h = -std::sqrt(std::max(0.0, 1.0 - (earth::kGroundRadius_m / r) * (earth::kGroundRadius_m / r)));
  // A view this close to the geometric horizon may fall on the other side of it in float than in
  // double: both answers are right for their side, so only finiteness is asserted there.
  return std::abs(mu - mu_h) < 2e-6 || std::abs(mu) < 2e-6f;
}

const std::vector<float> kLengths_m = {0.0f, 1e-3f, 1.0f, 50.0f, 1e3f, 2e4f, 1e5f, 3e5f, std::numeric_limits<float>::infinity()};

TEST(ModelBatch, SkyRadianceBatchMatchesThePerDirectionForm) {
  const std::vector<View> v = views();
  ASSERT_LE(v.size(), static_cast<std::size_t>(4 * ViewBatch::kCapacity));
  int compared = 0;
  for (const Case& c : cases()) {
    bool refused = false;
    const auto model = prepared(c, refused);
    if (refused) continue;
    for (std::size_t start = 0; start < v.size(); start += ViewBatch::kCapacity) {
      ViewBatch batch;
      for (std::size_t i = start; i < std::min(v.size(), start + ViewBatch::kCapacity); ++i) batch.push(v[i].x, v[i].y, v[i].z, 0.0f);
      batch.pad();
      RgbBatch out;
      model->sky_radiance_batch(batch, out);
      std::vector<Rgb> want(batch.count);
      float scale = 0.0f;
      for (int i = 0; i < batch.count; ++i) {
        want[i] = model->sky_radiance(glm::dvec3(batch.x[i], batch.y[i], batch.z[i]));
        scale = std::max({scale, want[i].r, want[i].g, want[i].b});
      }
      for (int i = 0; i < batch.count; ++i) {
        const Rgb got = out.at(i);
        ASSERT_TRUE(is_finite(got) && got.r >= 0.0f && got.g >= 0.0f && got.b >= 0.0f)
            << c.model << " h " << c.altitude_m << " sun " << c.sun_zenith_deg << " T " << c.turbidity << " view z " << batch.z[i];
        if (near_horizon(batch.z[i], c.altitude_m)) continue;
        for (int k = 0; k < 3; ++k)
          ASSERT_TRUE(close(got[k], want[i][k], scale))
              << c.model << " h " << c.altitude_m << " sun " << c.sun_zenith_deg << " T " << c.turbidity << " view (" << batch.x[i]
              << ", " << batch.y[i] << ", " << batch.z[i] << ") channel " << k << ": batch " << got[k] << ", per direction " << want[i][k];
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 100000);
}

TEST(ModelBatch, SegmentBatchMatchesThePerDirectionForm) {
  const std::vector<View> v = views();
  int compared = 0;
  for (const Case& c : cases()) {
    bool refused = false;
    const auto model = prepared(c, refused);
    if (refused) continue;
    // Every view with every length, a batch at a time.
    std::vector<std::pair<View, float>> rays;
    for (const View& w : v)
      for (float d : kLengths_m) rays.push_back({w, d});
    for (std::size_t start = 0; start < rays.size(); start += ViewBatch::kCapacity) {
      ViewBatch batch;
      for (std::size_t i = start; i < std::min(rays.size(), start + ViewBatch::kCapacity); ++i)
        batch.push(rays[i].first.x, rays[i].first.y, rays[i].first.z, rays[i].second);
      batch.pad();
      RgbBatch t, s;
      model->segment_batch(batch, t, s);
      std::vector<SegmentLight> want(batch.count);
      float scale = 0.0f;
      for (int i = 0; i < batch.count; ++i) {
        want[i] = model->segment(glm::dvec3(batch.x[i], batch.y[i], batch.z[i]), batch.length_m[i]);
        scale = std::max({scale, want[i].inscatter.r, want[i].inscatter.g, want[i].inscatter.b});
      }
      for (int i = 0; i < batch.count; ++i) {
        const Rgb gt = t.at(i), gs = s.at(i);
        ASSERT_TRUE(is_finite(gt) && is_finite(gs) && gt.r >= 0.0f && gt.r <= 1.0f && gs.r >= 0.0f && gs.g >= 0.0f && gs.b >= 0.0f)
            << c.model << " view z " << batch.z[i] << " length " << batch.length_m[i];
        if (near_horizon(batch.z[i], c.altitude_m)) continue;
        for (int k = 0; k < 3; ++k) {
          const std::string where = c.model + " h " + std::to_string(c.altitude_m) + " sun " + std::to_string(c.sun_zenith_deg) +
                                    " T " + std::to_string(c.turbidity) + " view z " + std::to_string(batch.z[i]) + " length " +
                                    std::to_string(batch.length_m[i]) + " channel " + std::to_string(k);
          ASSERT_TRUE(close(gt[k], want[i].transmittance[k], 1.0f)) << where << ": transmittance " << gt[k] << " vs " << want[i].transmittance[k];
          ASSERT_TRUE(close(gs[k], want[i].inscatter[k], scale)) << where << ": inscatter " << gs[k] << " vs " << want[i].inscatter[k];
        }
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 1000000);
}

// A lane's bits do not depend on its neighbours or on where the batch ends (padding included).
TEST(ModelBatch, ALanesAnswerDoesNotDependOnItsBatch) {
  const std::vector<View> v = views();
  for (const char* name : {"none", "hoffman-preetham", "nielsen", "preetham", "thesis", "hosek-wilkie", "cie-clear", "cie-overcast"}) {
    bool refused = false;
    // The ground-level models refuse 3 km (their bound is 2 km): 1.5 km, still above the ground.
    const bool ground_level = std::string(name) == "hosek-wilkie" || std::string(name).rfind("cie-", 0) == 0;
    const auto model = prepared({name, ground_level ? 1500.0 : 3000.0, 60.0, 4.0}, refused);
    ASSERT_FALSE(refused) << name;
    ViewBatch full;
    for (int i = 0; i < ViewBatch::kCapacity; ++i) {
      const View& w = v[(static_cast<std::size_t>(i) * 7) % v.size()];
      full.push(w.x, w.y, w.z, kLengths_m[static_cast<std::size_t>(i) % kLengths_m.size()]);
    }
    RgbBatch sky_full, t_full, s_full;
    model->sky_radiance_batch(full, sky_full);
    model->segment_batch(full, t_full, s_full);
    for (int i : {0, 1, 2, 3, 5, 77, 130, 255}) {
      ViewBatch one;
      one.push(full.x[i], full.y[i], full.z[i], full.length_m[i]);
      one.pad();
      RgbBatch sky, t, s;
      model->sky_radiance_batch(one, sky);
      model->segment_batch(one, t, s);
      EXPECT_EQ(sky.at(0), sky_full.at(i)) << name << " lane " << i;
      EXPECT_EQ(t.at(0), t_full.at(i)) << name << " lane " << i;
      EXPECT_EQ(s.at(0), s_full.at(i)) << name << " lane " << i;
    }
  }
}

// The same for batches like a frame's: runs of views 0.06 deg apart (a 1280x720 frame's pixels),
// which the thesis texture and Nielsen's table answer per cell or per node pair when every lane
// shares one (or two) of them, and lane by lane otherwise. Each lane's bits must be those of the
// lane answered alone, on every path: rows sweeping the azimuth (crossing texel columns), columns
// sweeping the zenith through the horizon (crossing rows and the sky/ground tables), and a
// diagonal.
TEST(ModelBatch, FrameLikeRunsGiveEveryLaneTheBitsOfTheLaneAlone) {
  struct Sweep {
    double zenith0_deg, azimuth0_deg, dzenith_deg, dazimuth_deg;
  };
  const std::vector<Sweep> sweeps = {{60.0, 10.0, 0.0, 0.06}, {88.7, 170.0, 0.0, 0.06}, {95.0, 30.0, 0.0, 0.06},
                                     {80.0, 45.0, 0.06, 0.0},  {30.0, 300.0, 0.04, 0.05}};
  int lanes_compared = 0;
  for (const char* name : {"hoffman-preetham", "nielsen", "preetham", "thesis"}) {
    bool refused = false;
    const auto model = prepared({name, 1500.0, 70.0, 3.0}, refused);
    ASSERT_FALSE(refused) << name;
    for (const Sweep& w : sweeps) {
      ViewBatch run;
      for (int i = 0; i < ViewBatch::kCapacity; ++i) {
        const double t = (w.zenith0_deg + i * w.dzenith_deg) * kDeg, p = (w.azimuth0_deg + i * w.dazimuth_deg) * kDeg;
        const glm::vec3 d = glm::normalize(glm::vec3(glm::dvec3(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t))));
        run.push(d.x, d.y, d.z, kLengths_m[static_cast<std::size_t>(i / 37) % kLengths_m.size()]);
      }
      RgbBatch sky_run, t_run, s_run;
      model->sky_radiance_batch(run, sky_run);
      model->segment_batch(run, t_run, s_run);
      for (int i = 0; i < run.count; ++i) {
        ViewBatch one;
        one.push(run.x[i], run.y[i], run.z[i], run.length_m[i]);
        one.pad();
        RgbBatch sky, t, s;
        model->sky_radiance_batch(one, sky);
        model->segment_batch(one, t, s);
        ASSERT_EQ(sky.at(0), sky_run.at(i)) << name << " sweep from " << w.zenith0_deg << ", " << w.azimuth0_deg << " lane " << i;
        ASSERT_EQ(t.at(0), t_run.at(i)) << name << " lane " << i;
        ASSERT_EQ(s.at(0), s_run.at(i)) << name << " lane " << i;
        ++lanes_compared;
      }
    }
  }
  EXPECT_EQ(lanes_compared, 4 * 5 * ViewBatch::kCapacity);
}

}  // namespace
}  // namespace skyrender
