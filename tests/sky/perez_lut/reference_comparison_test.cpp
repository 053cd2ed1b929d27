// Against the reference solver (slow: each turbidity's solver precomputes its tables, ~20 s of CPU,
// once per build: they sit in the tests' shared model cache):
//   * the shipped LUT is what the default bake produces today: its header, and the cells of two
//     turbidities re-baked bit for bit;
//   * its fits converged and their residuals are below the bounds the docs state;
//   * the thesis sky against the reference at the layer altitudes and between them, for both
//     altitude interpolations, and between LUT cells (turbidity and sun zenith off the grid);
//   * the shipped LUT's sky at 0..30 km, at its layers and between them, within the bounds
//     docs/thesis-model.md states ("Layers").
// The tables printed here are the figures of docs/thesis-model.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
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
// wrong, not the model's limits. Twilight cells (sun zenith > 90 deg) have their own bounds: since
// reference solver version 6 put the Earth's shadow right (the twilight sky darker away from the
// sun, docs/reference-solver.md), the Perez function fits those skies worse: worst RMS 0.413 and
// worst direction 1.16 (version 5: 0.322 and 0.942, bounds 0.35 and 1.0), so 0.45 and 1.25.
TEST(ShippedLut, FitsConvergedWithResidualsBelowTheStatedBounds) {
  const ThesisLut lut = read_lut(kShippedLut);
  std::vector<double> rms;
  for (std::size_t l = 0; l < lut.grid.layer_altitudes_m.size(); ++l)
    for (std::size_t t = 0; t < lut.grid.turbidities.size(); ++t)
      for (std::size_t s = 0; s < lut.grid.sun_zeniths_deg.size(); ++s) {
        const FitStatistics& f = lut.cell(l, t, s).fit;
        const bool twilight = lut.grid.sun_zeniths_deg[s] > 90.0;
        EXPECT_TRUE(f.converged);
        EXPECT_LT(f.rms_rel_Y, twilight ? 0.45 : 0.30) << l << " " << t << " " << s;
        EXPECT_LT(f.max_rel_Y, twilight ? 1.25 : 0.80) << l << " " << t << " " << s;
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

// ---- The shipped LUT at and between its layers (docs/thesis-model.md, "Layers") ----
//
// The cases: the thesis's five layers 0, 6, 12, 20, 30 km and 3, 10, 16, 25 km between them (13
// cases, some altitudes twice), sun zeniths spread over 30..60 deg and turbidities over 2..6:
//   T = 2:   0 km / 30 deg, 10 km / 60 deg, 25 km / 45 deg
//   T = 3:   3 km / 45 deg, 12 km / 50 deg, 30 km / 35 deg
//   T = 4.5: 3 km / 55 deg, 6 km / 40 deg, 16 km / 30 deg, 20 km / 60 deg
//   T = 6:   0 km / 60 deg, 10 km / 35 deg, 25 km / 55 deg
// plus four cases at the middle of every interval between two of the LUT's layers (where linear
// interpolation is furthest from both layers): T = 2 / 30 deg, 3 / 40 deg, 4.5 / 50 deg, 6 / 60 deg;
// so a LUT is measured between all its layers, whatever they are. Views: true zenith 0..70 deg by 5, azimuth 0..345 deg by 15 (from the sun's
// vertical), more than 5 deg from the sun; the model's sky as rendered (sky_radiance: the texture,
// RGB back to luminance) against the reference sky source's spectrum at the same conditions.
struct LayerCase {
  double altitude_km, sun_zenith_deg, turbidity;
};

const LayerCase kLayerCases[] = {
    {0, 30, 2},  {10, 60, 2}, {25, 45, 2},   {3, 45, 3},   {12, 50, 3},   {30, 35, 3}, {3, 55, 4.5},
    {6, 40, 4.5}, {16, 30, 4.5}, {20, 60, 4.5}, {0, 60, 6}, {10, 35, 6}, {25, 55, 6},
};

struct Quantiles {
  double median = 0, p95 = 0;
  std::size_t n = 0;
};
Quantiles quantiles(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return {};
  return {v[v.size() / 2], v[v.size() * 95 / 100], v.size()};
}

// Relative luminance errors |Y / Y_ref - 1| of one case's views.
std::vector<double> layer_case_errors(ThesisModel& thesis, AtmosphereModel& reference, const SkyConditions& c) {
  thesis.prepare(c);
  reference.prepare(c);
  std::vector<double> rel;
  for (double zenith_deg = 0.0; zenith_deg <= 70.01; zenith_deg += 5.0)
    for (double az_deg = 0.0; az_deg < 359.99; az_deg += 15.0) {
      if (zenith_deg == 0.0 && az_deg > 0.0) continue;  // the zenith once
      const glm::dvec3 v = to_sun_frame({zenith_deg * kDeg, az_deg * kDeg});
      if (angle_to_sun_rad(v, c.sun_zenith_rad) <= 5.0 * kDeg) continue;
      const double y_ref = to_Yxy(spectrum_to_xyz(*reference.sky_spectrum(v))).Y;
      const double y = to_Yxy(to_xyz(thesis.sky_radiance(v))).Y;
      rel.push_back(std::abs(y / y_ref - 1.0));
    }
  return rel;
}

struct LayerErrors {
  Quantiles overall, at_layers, between_layers, fixed_cases;  // fixed_cases: the 13 of kLayerCases
  std::map<double, Quantiles> by_altitude_km;  // each altitude's cases pooled
};

// One reference source per turbidity (its tables take seconds), kept for every LUT measured.
AtmosphereModel* layer_reference(double turbidity) {
  static std::map<double, std::unique_ptr<AtmosphereModel>> sources;
  std::unique_ptr<AtmosphereModel>& s = sources[turbidity];
  if (!s) s = make_reference_sky_source(AtmosphereParameters{}, turbidity, SKYRENDER_TEST_TABLE_DIR);
  return s.get();
}

// The LUT with only the layers `keep_km` of its own (to compare layer sets from one dense bake;
// the fits' chains start differently in a bake of the subset, so its cells are close, not equal).
ThesisLut layer_subset(const ThesisLut& lut, const std::vector<double>& keep_km) {
  ThesisLut out = lut;
  out.grid.layer_altitudes_m.clear();
  out.cells.clear();
  const std::size_t per_layer = lut.grid.turbidities.size() * lut.grid.sun_zeniths_deg.size();
  for (double km : keep_km) {
    const auto it = std::find(lut.grid.layer_altitudes_m.begin(), lut.grid.layer_altitudes_m.end(), km * 1000.0);
    if (it == lut.grid.layer_altitudes_m.end()) throw std::runtime_error("no layer at " + std::to_string(km) + " km");
    const std::size_t l = static_cast<std::size_t>(it - lut.grid.layer_altitudes_m.begin());
    out.grid.layer_altitudes_m.push_back(km * 1000.0);
    out.cells.insert(out.cells.end(), lut.cells.begin() + l * per_layer, lut.cells.begin() + (l + 1) * per_layer);
  }
  return out;
}

// Measures `lut` (named `name` in the table) over the cases; prints one row per case and the
// pooled rows.
LayerErrors measure_layers(const ThesisLut& lut, const std::string& name) {
  std::vector<LayerCase> cases(std::begin(kLayerCases), std::end(kLayerCases));
  const std::size_t n_fixed = cases.size();
  const std::vector<double>& z = lut.grid.layer_altitudes_m;
  const LayerCase cycle[] = {{0, 30, 2}, {0, 40, 3}, {0, 50, 4.5}, {0, 60, 6}};
  for (std::size_t i = 0; i + 1 < z.size(); ++i)
    for (LayerCase k : cycle) {
      k.altitude_km = 0.5e-3 * (z[i] + z[i + 1]);
      cases.push_back(k);
    }
  std::vector<bool> fixed(cases.size(), false);
  for (std::size_t i = 0; i < n_fixed; ++i) fixed[i] = true;
  std::vector<std::size_t> order(cases.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cases[a].turbidity < cases[b].turbidity; });
  std::ostringstream layers;
  for (std::size_t i = 0; i < z.size(); ++i) layers << (i ? ", " : "") << z[i] / 1000.0;
  std::printf("LUT %s, layers %s km\n| altitude km | at a layer | T | sun zenith deg | median | p95 |\n", name.c_str(),
              layers.str().c_str());
  std::vector<double> all, at, between, fixed_all;
  std::map<double, std::vector<double>> by_altitude;
  for (std::size_t i : order) {
    const LayerCase& k = cases[i];
    AtmosphereModel* reference = layer_reference(k.turbidity);
    AtmosphereParameters atmosphere;
    atmosphere.turbidity = k.turbidity;
    ThesisModel thesis(lut, atmosphere, AltitudeInterpolation::kLogLuminance, name);
    const SkyConditions c{k.altitude_km * 1000.0, k.sun_zenith_deg * kDeg};
    const std::vector<double> rel = layer_case_errors(thesis, *reference, c);
    const bool at_layer = std::find(z.begin(), z.end(), c.observer_altitude_m) != z.end();
    const Quantiles q = quantiles(rel);
    std::printf("| %g | %s | %g | %g | %.3f | %.3f |\n", k.altitude_km, at_layer ? "yes" : "no", k.turbidity,
                k.sun_zenith_deg, q.median, q.p95);
    all.insert(all.end(), rel.begin(), rel.end());
    if (fixed[i]) fixed_all.insert(fixed_all.end(), rel.begin(), rel.end());
    (at_layer ? at : between).insert((at_layer ? at : between).end(), rel.begin(), rel.end());
    by_altitude[k.altitude_km].insert(by_altitude[k.altitude_km].end(), rel.begin(), rel.end());
  }
  LayerErrors e{quantiles(all), quantiles(at), quantiles(between), quantiles(fixed_all), {}};
  std::printf("| altitude km | at a layer | median | p95 | views |\n");
  for (const auto& [h, rel] : by_altitude) {
    e.by_altitude_km[h] = quantiles(rel);
    const bool at_layer = std::find(z.begin(), z.end(), h * 1000.0) != z.end();
    std::printf("| %g | %s | %.3f | %.3f | %zu |\n", h, at_layer ? "yes" : "no", e.by_altitude_km[h].median,
                e.by_altitude_km[h].p95, e.by_altitude_km[h].n);
  }
  std::printf("| pooled | median | p95 | views |\n");
  std::printf("| overall | %.3f | %.3f | %zu |\n", e.overall.median, e.overall.p95, e.overall.n);
  std::printf("| the 13 fixed cases | %.3f | %.3f | %zu |\n", e.fixed_cases.median, e.fixed_cases.p95, e.fixed_cases.n);
  std::printf("| at layers | %.3f | %.3f | %zu |\n", e.at_layers.median, e.at_layers.p95, e.at_layers.n);
  std::printf("| between layers | %.3f | %.3f | %zu |\n", e.between_layers.median, e.between_layers.p95,
              e.between_layers.n);
  return e;
}

// The bounds docs/thesis-model.md states for the shipped LUT: median below 5 % and p95 below 15 %
// at every altitude of the cases (each altitude's cases pooled), so at and between its layers.
// SKYRENDER_LAYERS_LUT=path/to/x.lut also measures (prints, no bounds) another LUT, e.g.
// configs/lut/thesis5.yaml's bake; with SKYRENDER_LAYERS_KM="0,3,6,...;0,6,..." the given subsets
// of its layers, one after the other (how the default's layers were chosen from one dense bake).
TEST(ShippedLut, HoldsBetweenItsLayers) {
  const LayerErrors e = measure_layers(read_lut(kShippedLut), "default.lut");
  for (const auto& [h_km, q] : e.by_altitude_km) {
    EXPECT_LT(q.median, 0.05) << h_km << " km";
    EXPECT_LT(q.p95, 0.15) << h_km << " km";
  }
  EXPECT_LT(e.between_layers.median, 0.05);
  EXPECT_LT(e.between_layers.p95, 0.15);
  const char* other = std::getenv("SKYRENDER_LAYERS_LUT");
  if (!other) return;
  const ThesisLut lut = read_lut(other);
  const char* subsets = std::getenv("SKYRENDER_LAYERS_KM");
  if (!subsets) {
    measure_layers(lut, other);
    return;
  }
  std::stringstream sets(subsets);
  for (std::string set; std::getline(sets, set, ';');) {
    std::vector<double> keep_km;
    std::stringstream values(set);
    for (std::string v; std::getline(values, v, ',');) keep_km.push_back(std::stod(v));
    measure_layers(layer_subset(lut, keep_km), std::string(other) + " subset");
  }
}

TEST(ThesisAgainstReference, AtAndBetweenTheLayers) {
  const ThesisLut lut = read_lut(kShippedLut);
  auto reference = make_reference_sky_source(AtmosphereParameters{}, 3.0, SKYRENDER_TEST_TABLE_DIR);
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
    auto reference = make_reference_sky_source(AtmosphereParameters{}, T, SKYRENDER_TEST_TABLE_DIR);  // its tables: once per T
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
