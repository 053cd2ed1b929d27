// `precomputed` against the reference solver it is built from, at the default table sizes: sky
// radiance over all view directions and segments of any length (grazing, through the Earth's
// shadow, down to the ground), at altitudes 0-60 km and suns 0-96 deg. The reference's exact
// spectral answers (one ray march each) collapsed to Rgb as the reference model collapses them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/common/math_constants.h"
#include "core/radiative/reference_solver.h"
#include "core/radiative/view_table.h"
#include "core/sky/precomputed/pixel_lanes.h"
#include "core/sky/precomputed/precomputed_model.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

PrecomputedModelSettings settings() {
  PrecomputedModelSettings s;
  s.cache_dir = SKYRENDER_TEST_TABLE_CACHE_DIR;
  return s;
}

glm::dvec3 direction(double theta_deg, double phi_deg) {
  return {std::sin(theta_deg * kDegToRad) * std::cos(phi_deg * kDegToRad), std::sin(theta_deg * kDegToRad) * std::sin(phi_deg * kDegToRad),
          std::cos(theta_deg * kDegToRad)};
}


struct Stats {
  std::vector<double> e;
  void add(double v) { e.push_back(v); }
  double q(double p) {
    std::sort(e.begin(), e.end());
    return e.empty() ? 0.0 : e[std::min(e.size() - 1, static_cast<std::size_t>(p * e.size()))];
  }
};

// Relative luminance error, the bench's metric, with a floor of 1e-3 of the case's zenith sky so
// that the black sky of deep twilight is not divided by ~0.
double relative_error(double a, double b, double floor) { return std::abs(a - b) / std::max({std::abs(b), floor, 1e-9}); }

class PrecomputedAccuracy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new PrecomputedModel(AtmosphereParameters{}, settings());
    model_->prepare({0.0, 0.0});
    SolverSettings ss;
    ss.cache_dir = SKYRENDER_TEST_TABLE_CACHE_DIR;
    solver_ = new ReferenceSolver(Atmosphere(AtmosphereParameters{}), ss);
    std::printf("tables %.1f MB, built or loaded in %.3f s (%s)\n", model_->tables().bytes() / 1e6, model_->build_seconds(),
                model_->loaded_from_cache() ? "cache" : "built");
  }
  static void TearDownTestSuite() {
    delete model_;
    delete solver_;
  }
  static PrecomputedModel* model_;
  static ReferenceSolver* solver_;
};
PrecomputedModel* PrecomputedAccuracy::model_ = nullptr;
ReferenceSolver* PrecomputedAccuracy::solver_ = nullptr;

TEST_F(PrecomputedAccuracy, SkyAgainstTheReference) {
  const double Rg = solver_->atmosphere().ground_radius_m();
  Stats all, twilight;
  int printed = 0;
  for (double alt : {0.0, 500.0, 3000.0, 10000.0, 30000.0, 60000.0}) {
    for (double sun : {0.0, 30.0, 60.0, 80.0, 88.0, 93.0, 96.0}) {
      model_->prepare({alt, sun * kDegToRad});
      const double mu_s = std::cos(sun * kDegToRad);
      const double zenith = luminance(spectrum_to_rgb(solver_->sky_radiance(Rg + alt, 1.0, mu_s, mu_s)));
      Stats c;
      for (double th = 0.0; th <= 180.0; th += 7.5) {
        for (double ph = 0.0; ph <= 180.0; ph += 30.0) {
          const glm::dvec3 v = direction(th, ph);
          const double nu = v.x * std::sin(sun * kDegToRad) + v.z * mu_s;
          const double ref = luminance(spectrum_to_rgb(solver_->sky_radiance(Rg + alt, v.z, mu_s, nu)));
          const Rgb p = model_->sky_radiance(v);
          ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b));
          const double e = relative_error(luminance(p), ref, 1e-3 * zenith);
          c.add(e);
          (sun <= 88.0 ? all : twilight).add(e);
          if (e > 0.3 && sun < 90.0 && ++printed <= 30)
            std::printf("  worst sky: alt %.0f sun %.0f th %.1f ph %.0f: %.4g vs %.4g\n", alt, sun, th, ph, luminance(p), ref);
        }
      }
      std::printf("sky alt %6.0f m sun %4.1f deg: median %.4f p90 %.4f max %.4f (prepare %.2f ms)\n", alt, sun, c.q(0.5), c.q(0.9),
                  c.q(1.0), model_->last_prepare_ms());
    }
  }
  std::printf("sky, sun <= 88 deg: median %.4f p90 %.4f p99 %.4f; twilight (93, 96 deg): median %.4f p90 %.4f\n", all.q(0.5),
              all.q(0.9), all.q(0.99), twilight.q(0.5), twilight.q(0.9));
  // Bounds on the sun-lit cases; twilight (where the reference's own Earth-shadow term is being
  // revised) is reported, not bounded.
  EXPECT_LT(all.q(0.5), 0.02);
  EXPECT_LT(all.q(0.9), 0.06);
}

TEST_F(PrecomputedAccuracy, SegmentsAgainstTheReference) {
  const double Rg = solver_->atmosphere().ground_radius_m();
  Stats in_all, tr_all, in_twilight;
  int printed = 0;
  for (double alt : {0.0, 500.0, 3000.0, 10000.0, 30000.0}) {
    for (double sun : {20.0, 60.0, 85.0, 93.0}) {
      model_->prepare({alt, sun * kDegToRad});
      const double mu_s = std::cos(sun * kDegToRad);
      Stats in, tr;
      for (double th : {30.0, 60.0, 80.0, 88.0, 89.5, 90.0, 90.5, 91.0, 92.0, 95.0, 100.0, 120.0, 150.0}) {
        for (double ph : {0.0, 90.0, 180.0}) {
          for (double d : {200.0, 2000.0, 10000.0, 30000.0, 100000.0, 300000.0}) {
            const glm::dvec3 v = direction(th, ph);
            const double nu = v.x * std::sin(sun * kDegToRad) + v.z * mu_s;
            const SegmentSpectrum ref = solver_->segment(Rg + alt, v.z, mu_s, nu, d);
            const Rgb ref_in = spectrum_to_rgb(ref.inscatter), ref_t = rgb_transmittance(ref.transmittance);
            // The in-scatter's floor: the sky's zenith there (the object in front of which it is seen).
            const double floor = luminance(spectrum_to_rgb(solver_->sky_radiance(Rg + alt, 1.0, mu_s, mu_s))) * 0.05;
            const SegmentLight p = model_->segment(v, d);
            ASSERT_TRUE(std::isfinite(p.inscatter.r) && std::isfinite(p.transmittance.g));
            const double e = relative_error(luminance(p.inscatter), luminance(ref_in), floor);
            const double et = std::abs(luminance(p.transmittance) - luminance(ref_t));
            in.add(e), tr.add(et), tr_all.add(et);
            (sun <= 88.0 ? in_all : in_twilight).add(e);
            if (et > 0.02 && ++printed <= 60)
              std::printf("  worst T: alt %.0f sun %.0f th %.1f ph %.0f d %.0f: T %.4f vs %.4f\n", alt, sun, th, ph, d,
                          luminance(p.transmittance), luminance(ref_t));
            if (e > 0.5 && sun <= 88.0 && ++printed <= 40)
              std::printf("  worst: alt %.0f sun %.0f th %.1f ph %.0f d %.0f: %.4g vs %.4g (T %.4f vs %.4f)\n", alt, sun, th, ph, d,
                          luminance(p.inscatter), luminance(ref_in), luminance(p.transmittance), luminance(ref_t));
          }
        }
      }
      std::printf("segment alt %6.0f sun %4.1f: inscatter median %.4f p90 %.4f max %.4f; transmittance |dT| median %.4f max %.4f\n",
                  alt, sun, in.q(0.5), in.q(0.9), in.q(1.0), tr.q(0.5), tr.q(1.0));
    }
  }
  std::printf("segments, sun <= 88 deg: inscatter median %.4f p90 %.4f p99 %.4f; twilight median %.4f p90 %.4f; |dT| median %.4f p99 %.4f\n",
              in_all.q(0.5), in_all.q(0.9), in_all.q(0.99), in_twilight.q(0.5), in_twilight.q(0.9), tr_all.q(0.5), tr_all.q(0.99));
  EXPECT_LT(in_all.q(0.5), 0.02);
  EXPECT_LT(in_all.q(0.9), 0.08);
  EXPECT_LT(tr_all.q(0.99), 0.02);
}

// The per-pixel path gives the same bits four lanes wide and eight lanes wide (this file is
// compiled with the kernels' options, so Float8 exists where the build has AVX2), on the default
// tables, over altitudes, suns (twilight included), every view direction with the grazing ones,
// and lengths from 0 to past the ground sphere.
TEST_F(PrecomputedAccuracy, FourAndEightLanesGiveTheSameBits) {
#if !defined(__AVX2__)
  GTEST_SKIP() << "this build has four lanes only; scripts/check-lane-widths.sh compares the widths across builds";
#else
  PrecomputedModel m(AtmosphereParameters{}, settings());
  int compared = 0;
  for (double alt : {0.0, 800.0, 12000.0, 59000.0}) {
    for (double sun : {0.0, 60.0, 89.5, 95.0}) {
      m.prepare({alt, sun * kDegToRad});
      ViewBatch b;
      const double lengths[] = {0.0, 1.0, 350.0, 2e4, 3e5, 2e6, 1e30};
      for (int i = 0; i < ViewBatch::kCapacity; ++i) {
        const double theta = i < 200 ? 180.0 * i / 199.0 : 89.0 + 2.0 * (i - 200) / 55.0;
        const glm::dvec3 v = direction(theta, 47.0 * i);
        b.push(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z), static_cast<float>(lengths[i % 7]));
      }
      b.pad();
      RgbBatch sky4, sky8, t4, t8, s4, s8;
      precomputed_sky_lanes<Float4>(m.pixel_frame(), b, sky4);
      precomputed_sky_lanes<Float8>(m.pixel_frame(), b, sky8);
      precomputed_segment_lanes<Float4>(m.pixel_frame(), b, t4, s4);
      precomputed_segment_lanes<Float8>(m.pixel_frame(), b, t8, s8);
      for (int i = 0; i < b.count; ++i) {
        for (const auto& [four, eight] : {std::pair{&sky4, &sky8}, std::pair{&t4, &t8}, std::pair{&s4, &s8}}) {
          const Rgb a = four->at(i), c = eight->at(i);
          ASSERT_TRUE(std::isfinite(a.r) && std::isfinite(a.g) && std::isfinite(a.b)) << alt << " " << sun << " " << i;
          ASSERT_EQ(std::memcmp(&a, &c, sizeof a), 0) << alt << " " << sun << " lane " << i << ": " << a.r << " vs " << c.r;
        }
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 16 * ViewBatch::kCapacity);
#endif
}

}  // namespace
}  // namespace skyrender
