// Against the reference solver (slow: each turbidity's solver precomputes its tables, ~7 s):
//   * the shipped LUT is what the default bake produces today: its header, and the cells of two
//     turbidities re-baked bit for bit;
//   * its fits converged and their residuals are below the bounds the docs state;
//   * the thesis sky against the reference at the layer altitudes and between them, for both
//     altitude interpolations, and between LUT cells (turbidity and sun zenith off the grid).
// The tables printed here are the figures of docs/thesis-model.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/spectral/spectral_data.h"
#include "core/bake/bake.h"
#include "core/sky/perez_lut/lut_file.h"
#include "core/bake/reference_sky_source.h"
#include "core/sky/perez_lut/thesis_model.h"

namespace skyrender {
namespace {

constexpr double kDeg = kPi / 180.0;
const std::string kShippedLut = std::string(SKYRENDER_SOURCE_DIR) + "/configs/lut/default.lut";

// The LUT's header: its input hash is that of the default bake config with today's solver (a
// change of the grid, the directions, the fit settings, the atmosphere or the solver's version
// makes it stale), and the file round-trips through the reader and writer bit for bit.
TEST(ShippedLut, HeaderIsTheDefaultBakesAndTheFileRoundTrips) {
  const BakeConfig config = parse_bake_config(std::string(default_bake_config_yaml()), kDefaultBakeConfigName);
  const std::string shipped = read_file(kShippedLut);
  const ThesisLut lut = read_lut(kShippedLut);
  EXPECT_EQ(lut.input_hash, bake_input_hash(config, make_sky_source(config)))
      << "configs/lut/default.lut is stale: re-bake it with the default config";
  EXPECT_TRUE(serialize_lut(lut) == shipped);
}

// The cells: the bake's chains are independent, one per turbidity (core/bake/bake.cpp), so the
// first and the last turbidity of the default grid (the clearest and the haziest sky, the latter
// the solver's hardest case) are re-baked here and must equal the shipped cells bit for bit. The
// whole file is re-baked by `skyrender bake --out x.lut` followed by `cmp x.lut
// configs/lut/default.lut` (docs/thesis-model.md); the two turbidities take a quarter of its time.
TEST(ShippedLut, CellsOfTheFirstAndLastTurbidityAreWhatTheBakeProduces) {
  const BakeConfig config = parse_bake_config(std::string(default_bake_config_yaml()), kDefaultBakeConfigName);
  const ThesisLut shipped = read_lut(kShippedLut);
  const std::vector<double>& turbidities = config.grid.turbidities;
  ASSERT_GE(turbidities.size(), 2u);
  BakeConfig ends = config;
  ends.grid.turbidities = {turbidities.front(), turbidities.back()};
  const ThesisLut fresh = bake_lut(ends, make_sky_source(ends), 0);
  const std::size_t layers = config.grid.layer_altitudes_m.size(), suns = config.grid.sun_zeniths_deg.size();
  const std::size_t shipped_t[2] = {0, turbidities.size() - 1};
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t l = 0; l < layers; ++l)
      for (std::size_t s = 0; s < suns; ++s)
        EXPECT_TRUE(fresh.cell(l, k, s) == shipped.cell(l, shipped_t[k], s))
            << "cell " << cell_name(config.grid.layer_altitudes_m[l], turbidities[shipped_t[k]], config.grid.sun_zeniths_deg[s])
            << " differs from configs/lut/default.lut: re-bake it with the default config";
}

// Stated in docs/thesis-model.md, from the default bake: the Perez function cannot follow the
// physical sky closely (the limb brightening at altitude, the horizon band at a low sun, the
// twilight sky with the sun below the horizon), so the bounds are loose; they catch a fit that went
// wrong, not the model's limits. Twilight cells (sun zenith > 90 deg) have their own bounds.
TEST(ShippedLut, FitsConvergedWithResidualsBelowTheStatedBounds) {
  const ThesisLut lut = read_lut(kShippedLut);
  std::vector<double> rms;
  for (std::size_t l = 0; l < lut.grid.layer_altitudes_m.size(); ++l)
    for (std::size_t t = 0; t < lut.grid.turbidities.size(); ++t)
      for (std::size_t s = 0; s < lut.grid.sun_zeniths_deg.size(); ++s) {
        const FitStatistics& f = lut.cell(l, t, s).fit;
        const bool twilight = lut.grid.sun_zeniths_deg[s] > 90.0;
        EXPECT_TRUE(f.converged);
        EXPECT_LT(f.rms_rel_Y, twilight ? 0.35 : 0.30) << l << " " << t << " " << s;
        EXPECT_LT(f.max_rel_Y, twilight ? 1.0 : 0.80) << l << " " << t << " " << s;
        EXPECT_LT(f.max_abs_dx, twilight ? 0.10 : 0.06) << l << " " << t << " " << s;
        EXPECT_LT(f.max_abs_dy, twilight ? 0.10 : 0.06) << l << " " << t << " " << s;
        if (!twilight) rms.push_back(f.rms_rel_Y);
      }
  std::sort(rms.begin(), rms.end());
  EXPECT_LT(rms[rms.size() / 2], 0.12);
}

struct Errors {
  double median = 0, p95 = 0, max_dxy = 0;
};

// The thesis sky (from the LUT, before the texture) against the reference sky over the directions
// above the observer's geometric horizon: remapped zenith 0..87.5 deg by 2.5, azimuth 0..180 by 10.
Errors compare(ThesisModel& thesis, AtmosphereModel& reference, const SkyConditions& c, bool texture = false) {
  thesis.prepare(c);
  reference.prepare(c);
  const double dip = horizon_dip_rad(c.observer_altitude_m);
  std::vector<double> rel;
  Errors e;
  for (double tp = 0.0; tp <= 87.6; tp += 2.5)
    for (double az = 0.0; az <= 180.0; az += 10.0) {
      const glm::dvec3 v = to_sun_frame({true_zenith_rad(tp * kDeg, dip), az * kDeg});
      const Yxy ref = to_Yxy(spectrum_to_xyz(*reference.sky_spectrum(v)));
      const Yxy ours = texture ? to_Yxy(to_xyz(thesis.sky_radiance(v))) : thesis.sky_yxy_direct(v);
      rel.push_back(std::abs(ours.Y / ref.Y - 1.0));
      e.max_dxy = std::max({e.max_dxy, std::abs(ours.x - ref.x), std::abs(ours.y - ref.y)});
    }
  std::sort(rel.begin(), rel.end());
  e.median = rel[rel.size() / 2];
  e.p95 = rel[rel.size() * 95 / 100];
  return e;
}

TEST(ThesisAgainstReference, AtAndBetweenTheLayers) {
  const ThesisLut lut = read_lut(kShippedLut);
  auto reference = make_reference_sky_source(AtmosphereParameters{}, 3.0);
  std::printf("| altitude km | sun zenith deg | lagrange median | p95 | max dxy | log-luminance median | p95 | max dxy |\n");
  for (double h_km : {0.0, 3.0, 6.0, 9.0, 12.0, 16.0, 20.0, 25.0, 30.0})
    for (double sun : {30.0, 60.0, 86.0, 93.0}) {
      const SkyConditions c{h_km * 1000.0, sun * kDeg};
      ThesisModel lagrange(lut, AtmosphereParameters{}, AltitudeInterpolation::kLagrange, "default.lut");
      ThesisModel loglum(lut, AtmosphereParameters{}, AltitudeInterpolation::kLogLuminance, "default.lut");
      const Errors a = compare(lagrange, *reference, c), b = compare(loglum, *reference, c);
      std::printf("| %g | %g | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", h_km, sun, a.median, a.p95, a.max_dxy,
                  b.median, b.p95, b.max_dxy);
      // Bounds stated in the docs: the Perez fit's own error (median ~9 %) dominates; the median
      // luminance error stays below 25 % and chromaticity within 0.06 everywhere in 0..30 km in
      // daylight. Twilight (sun zenith > 90 deg): median below 30 %; its chromaticity is not
      // bounded here (0.11 between 12 and 20 km; docs/thesis-model.md).
      const bool twilight = sun > 90.0;
      EXPECT_LT(b.median, twilight ? 0.30 : 0.25) << h_km << " " << sun;
      EXPECT_LT(a.median, twilight ? 0.30 : 0.25) << h_km << " " << sun;
      if (!twilight) {
        EXPECT_LT(b.max_dxy, 0.06) << h_km << " " << sun;
      }
    }
}

TEST(ThesisAgainstReference, BetweenCellsTheInterpolationCostsLessThanTheFit) {
  // At conditions off the grid, compare (a) the thesis model (interpolated between cells) and (b)
  // a Perez fit made at exactly those conditions, both against the reference. The grid is fine
  // enough when (a) is not much worse than (b).
  const ThesisLut lut = read_lut(kShippedLut);
  std::printf("| altitude km | T | sun zenith deg | interpolated median | p95 | fitted here median | p95 |\n");
  for (double T : {5.0, 3.0}) {
    auto reference = make_reference_sky_source(AtmosphereParameters{}, T);  // its tables: once per T
    for (double sun : {35.0, 62.5, 84.5, 89.5}) {
      for (double h_km : {0.0, 12.0}) {
        const SkyConditions c{h_km * 1000.0, sun * kDeg};
        AtmosphereParameters atmosphere;
        atmosphere.turbidity = T;
        ThesisModel model(lut, atmosphere, AltitudeInterpolation::kLogLuminance, "default.lut");
        const Errors interpolated = compare(model, *reference, c);
        // A one-cell LUT fitted at c itself.
        ThesisLut here = lut;
        here.grid = {{h_km * 1000.0}, {T, T + 1e-9}, {sun, sun + 1e-9}};
        const SkyMap map = simulate_sky_map(*reference, c, lut.direction_set, lut.horizon_mapping);
        const LutCell cell = fit_sky_map(map, nullptr, "here");
        here.cells.assign(4, cell);
        ThesisModel fitted(here, atmosphere, AltitudeInterpolation::kLogLuminance, "here");
        const Errors direct = compare(fitted, *reference, c);
        std::printf("| %g | %g | %g | %.3f | %.3f | %.3f | %.3f |\n", h_km, T, sun, interpolated.median,
                    interpolated.p95, direct.median, direct.p95);
        EXPECT_LT(interpolated.median, direct.median + 0.03) << h_km << " " << T << " " << sun;
      }
    }
  }
}

}  // namespace
}  // namespace skyrender
