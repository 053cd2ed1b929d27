// Hard cases stay finite (issue 5): every model of make_model, over a grid of sun zeniths
// {0, 45, 89, 90, 91, 96} deg, observer altitudes {0, 1 mm, 5999.9 m, 6000 m, 29999 m, 30000 m}
// and turbidities {1, 1.5, 10} ({1, 10} for the table models, below), viewing straight up, straight down, exactly horizontal (towards,
// across and away from the sun) and grazing the ground sphere (at and just either side of the
// geometric horizon), with segments of {0, 1 mm, 600 km}: finite, non-negative radiance and
// transmittance in [0, 1] that does not grow with the length — or a documented refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "core/common/earth.h"
#include "core/sky/model_registry.h"
#include "tests/pipeline/pipeline_test_support.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;
using pipeline_test::shared_table_dir;

constexpr double kDeg = kPi / 180.0;
const double kSunZenithsDeg[] = {0, 45, 89, 90, 91, 96};
const double kAltitudesM[] = {0, 1e-3, 5999.9, 6000, 29999, 30000};
const double kTurbidities[] = {1, 1.5, 10};
// The table models (`reference`, `precomputed`: one full precomputation per turbidity, the slow
// executable's whole cost) skip 1.5: it is in the grid as the low end of the thesis LUT and of the
// analytic models' ranges, where those switch between fits or refuse; a table model has no
// boundary there, and T = 1 is the clearer of its two clear skies.
bool grid_turbidity_for(const std::string& model, double t) { return t != 1.5 || (model != "reference" && model != "precomputed"); }
const double kLengthsM[] = {0, 1e-3, 600e3};

struct View {
  std::string name;
  glm::dvec3 direction;  // sun frame: +z zenith, +x towards the sun's azimuth
};

// Views at azimuth `azimuth_deg` from the sun's with cos(zenith) `mu`.
glm::dvec3 direction(double mu, double azimuth_deg) {
  const double s = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  return {s * std::cos(azimuth_deg * kDeg), s * std::sin(azimuth_deg * kDeg), mu};
}

std::vector<View> views(double altitude_m) {
  std::vector<View> v = {{"up", {0, 0, 1}}, {"down", {0, 0, -1}}};
  const double mu_h = earth::mu_horizon(earth::kGroundRadius_m + altitude_m);
  for (const double az : {0.0, 90.0, 180.0}) {
    const std::string a = " az " + std::to_string(static_cast<int>(az));
    v.push_back({"horizontal" + a, direction(0.0, az)});
    v.push_back({"grazing" + a, direction(mu_h, az)});
    v.push_back({"grazing+1e-9" + a, direction(mu_h + 1e-9, az)});
    v.push_back({"grazing-1e-9" + a, direction(mu_h - 1e-9, az)});
  }
  return v;
}

bool finite_non_negative(Rgb c) { return is_finite(c) && c.r >= 0.0f && c.g >= 0.0f && c.b >= 0.0f; }
bool unit_interval(Rgb c) { return finite_non_negative(c) && c.r <= 1.0f && c.g <= 1.0f && c.b <= 1.0f; }
bool finite_non_negative(const Spectrum& s) {
  for (std::size_t i = 0; i < Spectrum::size(); ++i)
    if (!std::isfinite(s[i]) || s[i] < 0.0) return false;
  return true;
}
std::string str(Rgb c) { return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")"; }

class HardCases : public testing::TestWithParam<std::string> {};

TEST_P(HardCases, FiniteNonNegativeOrRefused) {
  ModelBuildOptions build;
  build.cache_dir = shared_table_dir();
  EXPECT_FALSE(make_model(GetParam(), build)->valid_range().empty());
  int answered = 0;
  std::map<std::string, int> refusals;
  for (const double t : kTurbidities) {
    if (!grid_turbidity_for(GetParam(), t)) continue;
    // The turbidity is the atmosphere's: one model per turbidity, as the renderer builds it.
    build.atmosphere.turbidity = t;
    const std::unique_ptr<AtmosphereModel> model = make_model(GetParam(), build);
    for (const double h : kAltitudesM)
      for (const double sz : kSunZenithsDeg) {
        SkyConditions c;
        c.observer_altitude_m = h;
        c.sun_zenith_rad = sz * kDeg;
        const std::string where = GetParam() + " T=" + std::to_string(t) + " h=" + std::to_string(h) + " m, sun zenith " + std::to_string(sz);
        if (const auto why = model->refuse(c)) {
          EXPECT_FALSE(why->empty()) << where << ": a refusal must say why";
          ++refusals[*why];
          continue;
        }
        ++answered;
        model->prepare(c);
        for (const View& v : views(h)) {
          const std::string at = where + ", view " + v.name;
          const Rgb sky = model->sky_radiance(v.direction);
          EXPECT_TRUE(finite_non_negative(sky)) << at << ": sky " << str(sky);
          if (const auto s = model->sky_spectrum(v.direction)) {
            EXPECT_TRUE(finite_non_negative(*s)) << at << ": sky spectrum";
          }
          Rgb previous_t(1.0f);
          for (const double d : kLengthsM) {
            const SegmentLight seg = model->segment(v.direction, d);
            EXPECT_TRUE(unit_interval(seg.transmittance)) << at << ", " << d << " m: transmittance " << str(seg.transmittance);
            EXPECT_TRUE(finite_non_negative(seg.inscatter)) << at << ", " << d << " m: inscatter " << str(seg.inscatter);
            // A longer segment lets through no more light.
            EXPECT_TRUE(seg.transmittance.r <= previous_t.r && seg.transmittance.g <= previous_t.g && seg.transmittance.b <= previous_t.b)
                << at << ", " << d << " m: transmittance " << str(seg.transmittance) << " above the shorter segment's " << str(previous_t);
            previous_t = seg.transmittance;
            if (const auto s = model->segment_spectrum(v.direction, d)) {
              EXPECT_TRUE(finite_non_negative(s->transmittance)) << at << ", " << d << " m: transmittance spectrum";
              EXPECT_TRUE(finite_non_negative(s->inscatter)) << at << ", " << d << " m: inscatter spectrum";
            }
          }
        }
      }
  }
  // What the model refused, for the record (the grid has 108 conditions).
  std::string summary;
  for (const auto& [why, n] : refusals) summary += "\n  " + std::to_string(n) + " x " + why;
  std::printf("%s: answered %d of 108 conditions; refused:%s\n", GetParam().c_str(), answered, summary.empty() ? " none" : summary.c_str());
  EXPECT_GT(answered, 0) << "a model that refuses everything is not tested";
}

// The reference model rebuilds its tables for every condition (minutes for the grid), and
// `precomputed` builds its tables once per turbidity (about a minute each): they run in the `slow`
// executable (SKYRENDER_HARD_CASES_SLOW), every other model in the fast one.
std::vector<std::string> models_of_this_executable() {
  std::vector<std::string> names;
  for (const auto& n : available_model_names())
    if ((n == "reference" || n == "precomputed") == (SKYRENDER_HARD_CASES_SLOW != 0)) names.push_back(n);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryModel, HardCases, testing::ValuesIn(models_of_this_executable()), [](const testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
});

}  // namespace
}  // namespace skyrender
