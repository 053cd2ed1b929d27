// Hosek & Wilkie 2012 (hosek-wilkie): the model against a small evaluator of the paper's formula
// written here from the CSV rows of core/sky/analytic/data/hosek_wilkie (read by this test, not
// through the model's embedded copy or helpers), the Bernstein blend's end points, the blends in
// turbidity and albedo, symmetry about the solar meridian, finiteness everywhere, the refusals.
#include "core/sky/analytic/hosek_wilkie_model.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "core/spectral/color.h"
#include "model_test_support.h"

namespace skyrender {
namespace {

using model_test::finite_non_negative;
using model_test::kDeg;
using model_test::view_dir;

using Key = std::tuple<char, int, int, int>;  // channel, albedo index, turbidity, control point
struct Data {
  std::map<Key, std::array<double, 9>> p;
  std::map<Key, double> radiance;
};

// The published CSVs, parsed here (comment lines start with '#', then a header).
const Data& data() {
  static const Data d = [] {
    Data out;
    const std::string dir = std::string(SKYRENDER_SOURCE_DIR) + "/core/sky/analytic/data/hosek_wilkie/";
    for (const char* file : {"xyz_coefficients.csv", "xyz_radiance.csv"}) {
      std::ifstream in(dir + file);
      EXPECT_TRUE(in.good()) << dir + file;
      std::string line;
      while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("channel", 0) == 0) continue;
        std::stringstream ss(line);
        std::string cell;
        std::vector<std::string> cells;
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        const Key k{cells[0][0], std::stoi(cells[1]), std::stoi(cells[2]), std::stoi(cells[3])};
        if (cells.size() == 13) {
          for (int i = 0; i < 9; ++i) out.p[k][i] = std::stod(cells[4 + i]);
        } else {
          out.radiance[k] = std::stod(cells[4]);
        }
      }
    }
    EXPECT_EQ(out.p.size(), 360u);
    EXPECT_EQ(out.radiance.size(), 360u);
    return out;
  }();
  return d;
}

// sum_k C(5,k) (1-s)^(5-k) s^k P_k, written out with std::pow.
double bernstein(const double P[6], double s) {
  const double C[6] = {1, 5, 10, 10, 5, 1};
  double sum = 0.0;
  for (int k = 0; k < 6; ++k) sum += C[k] * std::pow(1.0 - s, 5 - k) * std::pow(s, k) * P[k];
  return sum;
}

struct Params {
  double p[9];
  double LM;
};

// One channel's parameters at one integer turbidity and albedo index, blended over s.
Params raw_params(char channel, int albedo, int turbidity, double sun_zenith_deg) {
  const double elevation = (90.0 - sun_zenith_deg) * kDeg;
  const double s = std::cbrt(elevation / (kPi / 2.0));
  Params out{};
  double P[6];
  for (int i = 0; i < 9; ++i) {
    for (int k = 0; k < 6; ++k) P[k] = data().p.at({channel, albedo, turbidity, k})[i];
    out.p[i] = bernstein(P, s);
  }
  for (int k = 0; k < 6; ++k) P[k] = data().radiance.at({channel, albedo, turbidity, k});
  out.LM = bernstein(P, s);
  return out;
}

// L = L_M (1 + p0 exp(p1 / (cos theta + 0.01))) (p2 + p3 exp(p4 gamma) + p5 cos^2 gamma
//     + p6 chi(p8, gamma) + p7 sqrt(cos theta)), the paper's formula as printed.
double raw_formula(const Params& q, double theta, double gamma) {
  const double* p = q.p;
  const double chi = (1.0 + std::cos(gamma) * std::cos(gamma)) / std::pow(1.0 + p[8] * p[8] - 2.0 * p[8] * std::cos(gamma), 1.5);
  return q.LM * (1.0 + p[0] * std::exp(p[1] / (std::cos(theta) + 0.01))) *
         (p[2] + p[3] * std::exp(p[4] * gamma) + p[5] * std::cos(gamma) * std::cos(gamma) + p[6] * chi + p[7] * std::sqrt(std::cos(theta)));
}

// The Rgb (cd m^-2) of XYZ radiances (W m^-2 sr^-1) by the project's conversion.
Rgb rgb_of(double X, double Y, double Z) { return to_linear_srgb(Xyz{683.0 * X, 683.0 * Y, 683.0 * Z}); }

double gamma_of(const glm::dvec3& v, double sun_zenith_deg) {
  const glm::dvec3 sun{std::sin(sun_zenith_deg * kDeg), 0.0, std::cos(sun_zenith_deg * kDeg)};
  return std::acos(std::clamp(v.x * sun.x + v.y * sun.y + v.z * sun.z, -1.0, 1.0));
}

AtmosphereParameters atmosphere(double turbidity, double albedo) {
  AtmosphereParameters a;
  a.turbidity = turbidity;
  a.ground_albedo = albedo;
  return a;
}

SkyConditions at(double altitude_m, double sun_zenith_deg) {
  SkyConditions c;
  c.observer_altitude_m = altitude_m;
  c.sun_zenith_rad = sun_zenith_deg * kDeg;
  return c;
}

void expect_rgb_near(Rgb a, Rgb b, double rel, const std::string& where) {
  const double scale = std::max({std::abs(b.r), std::abs(b.g), std::abs(b.b)});
  EXPECT_NEAR(a.r, b.r, rel * scale) << where;
  EXPECT_NEAR(a.g, b.g, rel * scale) << where;
  EXPECT_NEAR(a.b, b.b, rel * scale) << where;
}

TEST(HosekWilkie, BernsteinBlendEndPointsAreTheControlPoints) {
  const std::array<double, 6> P = {3.0, -1.0, 7.0, 2.0, 5.0, 11.0};
  EXPECT_DOUBLE_EQ(quintic_bernstein_blend(P, 0.0), 3.0);
  EXPECT_DOUBLE_EQ(quintic_bernstein_blend(P, 1.0), 11.0);
  // A partition of unity: equal control points blend to themselves anywhere.
  EXPECT_NEAR(quintic_bernstein_blend({2.5, 2.5, 2.5, 2.5, 2.5, 2.5}, 0.37), 2.5, 1e-14);
  // s = 1/2: (P0 + 5 P1 + 10 P2 + 10 P3 + 5 P4 + P5) / 32, by hand: (3 - 5 + 70 + 20 + 25 + 11) / 32 = 124 / 32.
  EXPECT_NEAR(quintic_bernstein_blend(P, 0.5), 124.0 / 32.0, 1e-14);
  // s of the data: 1 with the sun at the zenith, 0 at the horizon, (1/3)^(1/3) at 30 deg elevation.
  EXPECT_DOUBLE_EQ(hosek_wilkie_elevation_parameter(0.0), 1.0);
  EXPECT_DOUBLE_EQ(hosek_wilkie_elevation_parameter(0.5 * kPi), 0.0);
  EXPECT_NEAR(hosek_wilkie_elevation_parameter(60.0 * kDeg), std::cbrt(1.0 / 3.0), 1e-14);
}

TEST(HosekWilkie, SunAtTheZenithIsTheLastControlPointUnblended) {
  // s = 1: the parameters are control point 5's rows as printed, no Bernstein weights at all.
  for (const int T : {2, 7}) {
    auto model = make_hosek_wilkie_model(atmosphere(T, 1.0));
    ASSERT_FALSE(model->refuse(at(0.0, 0.0)));
    model->prepare(at(0.0, 0.0));
    for (const auto& [zen, az] : {std::pair{0.0, 0.0}, {40.0, 10.0}, {75.0, 200.0}, {88.0, 90.0}}) {
      const glm::dvec3 v = view_dir(zen, az);
      double xyz[3];
      int i = 0;
      for (const char ch : {'X', 'Y', 'Z'}) {
        Params q{};
        const auto& row = data().p.at({ch, 1, T, 5});
        for (int j = 0; j < 9; ++j) q.p[j] = row[j];
        q.LM = data().radiance.at({ch, 1, T, 5});
        xyz[i++] = raw_formula(q, zen * kDeg, gamma_of(v, 0.0));
      }
      expect_rgb_near(model->sky_radiance(v), rgb_of(xyz[0], xyz[1], xyz[2]), 1e-5, "T " + std::to_string(T) + " view " + std::to_string(zen));
    }
  }
}

TEST(HosekWilkie, MatchesTheFormulaEvaluatedFromTheCsvAtIntegerTurbidities) {
  // Albedo 0, integer turbidities: the model is the data of one (T, albedo) blended over s only.
  for (const int T : {1, 4, 10})
    for (const double sun : {5.0, 30.0, 60.0, 85.0}) {
      auto model = make_hosek_wilkie_model(atmosphere(T, 0.0));
      ASSERT_FALSE(model->refuse(at(0.0, sun)));
      model->prepare(at(0.0, sun));
      for (const auto& [zen, az] : {std::pair{0.0, 0.0}, {45.0, 0.0}, {80.0, 120.0}, {60.0, 180.0}, {sun, 0.0}, {89.5, 30.0}}) {
        const glm::dvec3 v = view_dir(zen, az);
        const double g = gamma_of(v, sun);
        const Rgb expected = rgb_of(raw_formula(raw_params('X', 0, T, sun), zen * kDeg, g), raw_formula(raw_params('Y', 0, T, sun), zen * kDeg, g),
                                    raw_formula(raw_params('Z', 0, T, sun), zen * kDeg, g));
        const std::string where = "T " + std::to_string(T) + " sun " + std::to_string(sun) + " view " + std::to_string(zen) + "/" + std::to_string(az);
        ASSERT_GT(luminance(expected), 0.0f) << where;
        expect_rgb_near(model->sky_radiance(v), expected, 1e-5, where);
      }
    }
}

TEST(HosekWilkie, FractionalTurbidityAndAlbedoBlendTheParametersLinearly) {
  // T = 4.25, albedo 0.6: each parameter and L_M is the bilinear mix of the four corners' blends.
  const double T = 4.25, a = 0.6, sun = 40.0;
  auto model = make_hosek_wilkie_model(atmosphere(T, a));
  model->prepare(at(0.0, sun));
  const double w[2][2] = {{(1 - a) * 0.75, (1 - a) * 0.25}, {a * 0.75, a * 0.25}};  // [albedo][T 4, 5]
  for (const auto& [zen, az] : {std::pair{0.0, 0.0}, {50.0, 45.0}, {85.0, 160.0}}) {
    const glm::dvec3 v = view_dir(zen, az);
    double xyz[3];
    int i = 0;
    for (const char ch : {'X', 'Y', 'Z'}) {
      Params q{};
      for (int al = 0; al < 2; ++al)
        for (int t = 0; t < 2; ++t) {
          const Params c = raw_params(ch, al, 4 + t, sun);
          for (int j = 0; j < 9; ++j) q.p[j] += w[al][t] * c.p[j];
          q.LM += w[al][t] * c.LM;
        }
      xyz[i++] = raw_formula(q, zen * kDeg, gamma_of(v, sun));
    }
    expect_rgb_near(model->sky_radiance(v), rgb_of(xyz[0], xyz[1], xyz[2]), 1e-5, "view " + std::to_string(zen));
  }
}

TEST(HosekWilkie, TheDataKeepTheFormulaFinite) {
  // The claims of hosek_wilkie_model.cpp: every blend over s of p1 is < 0 (so exp(p1 / (cos theta +
  // 0.01)) <= 1 at the horizon) and of p8 within +-0.95 (chi's denominator >= 0.0025).
  double max_p1 = -1e9, max_abs_p8 = 0.0;
  for (const char ch : {'X', 'Y', 'Z'})
    for (int al = 0; al < 2; ++al)
      for (int T = 1; T <= 10; ++T)
        for (double sun = 0.0; sun <= 90.0; sun += 0.5) {
          const Params q = raw_params(ch, al, T, sun);
          max_p1 = std::max(max_p1, q.p[1]);
          max_abs_p8 = std::max(max_abs_p8, std::abs(q.p[8]));
        }
  EXPECT_LT(max_p1, 0.0);
  EXPECT_LT(max_abs_p8, 0.95);
}

TEST(HosekWilkie, SymmetricAboutTheSolarMeridianAndBrighterTowardTheSun) {
  for (const double T : {1.0, 3.3, 10.0}) {
    auto model = make_hosek_wilkie_model(atmosphere(T, 0.3));
    for (const double sun : {10.0, 45.0, 80.0}) {
      model->prepare(at(0.0, sun));
      for (const double zen : {20.0, 60.0, 89.0})
        for (const double az : {15.0, 70.0, 135.0}) {
          const Rgb a = model->sky_radiance(view_dir(zen, az)), b = model->sky_radiance(view_dir(zen, -az));
          expect_rgb_near(a, b, 1e-6, "az " + std::to_string(az));
        }
      EXPECT_GT(luminance(model->sky_radiance(view_dir(sun + 5.0, 0))), luminance(model->sky_radiance(view_dir(sun + 5.0, 180))));
    }
  }
}

TEST(HosekWilkie, FiniteAndNonNegativeEverywhereIncludingTheHorizon) {
  for (const double T : {1.0, 1.5, 2.7, 6.0, 10.0})
    for (const double albedo : {0.0, 0.5, 1.0}) {
      auto model = make_hosek_wilkie_model(atmosphere(T, albedo));
      for (const double h : {0.0, 1e-3, 1999.0})
        for (const double sun : {0.0, 30.0, 60.0, 89.0, 89.999}) {
          ASSERT_FALSE(model->refuse(at(h, sun)));
          model->prepare(at(h, sun));
          for (const glm::dvec3& v : model_test::hard_views(sun)) {
            EXPECT_TRUE(finite_non_negative(model->sky_radiance(v))) << T << " " << albedo << " " << h << " " << sun;
            for (const double d : {0.0, 1e-3, 5e3, 6e5, 1e7}) {
              const SegmentLight s = model->segment(v, d);
              EXPECT_TRUE(finite_non_negative(s.transmittance) && s.transmittance.r <= 1.0f && s.transmittance.g <= 1.0f &&
                          s.transmittance.b <= 1.0f);
              EXPECT_TRUE(finite_non_negative(s.inscatter));
            }
          }
          for (double zen = 80.0; zen <= 90.0; zen += 0.25)  // grazing views up to the horizontal
            EXPECT_TRUE(finite_non_negative(model->sky_radiance(view_dir(zen, 0.0))));
        }
    }
}

TEST(HosekWilkie, AerialPerspectiveAttenuatesWithDistance) {
  auto model = make_hosek_wilkie_model(atmosphere(3.0, 0.1));
  model->prepare(at(500.0, 50.0));
  const glm::dvec3 v = view_dir(90.0, 60.0);
  const SegmentLight none = model->segment(v, 0.0), near = model->segment(v, 1e3), far = model->segment(v, 1e5);
  EXPECT_EQ(none.transmittance, Rgb(1.0f));
  EXPECT_EQ(none.inscatter, Rgb(0.0f));
  EXPECT_LT(far.transmittance.g, near.transmittance.g);
  EXPECT_LT(far.transmittance.b, far.transmittance.r);  // blue is lost first
  EXPECT_GT(luminance(far.inscatter), luminance(near.inscatter));
}

TEST(HosekWilkie, RefusesWhatTheDataDoNotCover) {
  const auto refused = [](double T, double albedo, double h, double sun) {
    return make_hosek_wilkie_model(atmosphere(T, albedo))->refuse(at(h, sun)).has_value();
  };
  EXPECT_TRUE(refused(0.99, 0.1, 0.0, 30.0));
  EXPECT_TRUE(refused(10.01, 0.1, 0.0, 30.0));
  EXPECT_TRUE(refused(std::numeric_limits<double>::quiet_NaN(), 0.1, 0.0, 30.0));
  EXPECT_TRUE(refused(3.0, 1.1, 0.0, 30.0));
  EXPECT_TRUE(refused(3.0, 0.1, 0.0, 90.0));
  EXPECT_TRUE(refused(3.0, 0.1, 0.0, 95.0));
  EXPECT_TRUE(refused(3.0, 0.1, 0.0, -1.0));
  EXPECT_TRUE(refused(3.0, 0.1, 2001.0, 30.0));
  EXPECT_TRUE(refused(3.0, 0.1, -1.0, 30.0));
  EXPECT_FALSE(refused(1.0, 0.0, 0.0, 0.0));
  EXPECT_FALSE(refused(10.0, 1.0, 2000.0, 89.9));
  const auto why = make_hosek_wilkie_model(atmosphere(3.0, 0.1))->refuse(at(0.0, 91.0));
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("horizon"), std::string::npos) << *why;
}

}  // namespace
}  // namespace skyrender
