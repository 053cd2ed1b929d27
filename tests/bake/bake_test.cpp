// The bake: the same bytes whatever the thread count, every cell of a synthetic bake recovers the
// source's coefficients, the report has a row per cell, and bad configs are refused with their
// position.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/bake/bake.h"
#include "core/bake/bake_config.h"
#include "core/sky/perez_lut/lut_file.h"
#include "core/bake/synthetic_sky_model.h"
#include "core/radiative/reference_solver.h"
#include "core/radiative/table_cache.h"
#include "core/bake/reference_sky_source.h"
#include "tests/sky/perez_lut/test_lut.h"

namespace skyrender {
namespace {

TEST(Bake, SameBytesWhateverTheThreadCount) {
  BakeConfig c = test::small_synthetic_config(0.01);  // noisy: the fits take real iterations
  c.grid.layer_altitudes_m = {0.0, 30000.0};
  c.grid.turbidities = {2.0, 5.0};
  c.grid.sun_zeniths_deg = {30.0, 60.0, 85.0};
  const SkySource source = make_sky_source(c);
  const std::string one = serialize_lut(bake_lut(c, source, 1));
  const std::string two = serialize_lut(bake_lut(c, source, 2));
  EXPECT_EQ(one, two);
}

TEST(Bake, EveryCellRecoversTheSyntheticSky) {
  const ThesisLut& lut = test::small_synthetic_lut();
  const LutGrid& g = lut.grid;
  for (std::size_t l = 0; l < g.layer_altitudes_m.size(); ++l)
    for (std::size_t t = 0; t < g.turbidities.size(); ++t)
      for (std::size_t s = 0; s < g.sun_zeniths_deg.size(); ++s) {
        const LutCell& cell = lut.cell(l, t, s);
        EXPECT_TRUE(cell.fit.converged);
        // Exact Perez skies through float RGB: the fit error is float rounding.
        EXPECT_LT(cell.fit.max_rel_Y, 1e-5) << l << " " << t << " " << s;
        EXPECT_LT(cell.fit.max_abs_dx, 1e-5);
        const SyntheticSkyTruth truth =
            synthetic_sky_truth(g.turbidities[t], {g.layer_altitudes_m[l], g.sun_zeniths_deg[s] * kPi / 180.0});
        EXPECT_NEAR(cell.zenith_Y_cd_m2 / truth.zenith.Y, 1.0, 1e-6);
        EXPECT_NEAR(cell.zenith_x, truth.zenith.x, 1e-6);
      }
}

TEST(Bake, ReportHasAHeaderAndARowPerCell) {
  const ThesisLut& lut = test::small_synthetic_lut();
  const std::string csv = bake_report_csv(lut);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), lut.cells.size() + 1);
  EXPECT_EQ(csv.rfind("layer_altitude_m,turbidity,sun_zenith_deg,rms_rel_Y,max_rel_Y,max_abs_dx,max_abs_dy,", 0), 0u);
}

TEST(Bake, InputHashCoversTheInputs) {
  const BakeConfig c = test::small_synthetic_config();
  const SkySource s = make_sky_source(c);
  const std::uint64_t h = bake_input_hash(c, s);
  BakeConfig other = c;
  other.grid.sun_zeniths_deg.back() = 89.0;
  EXPECT_NE(bake_input_hash(other, s), h);
  other = c;
  other.directions = DirectionSet::kThesis271;
  EXPECT_NE(bake_input_hash(other, s), h);
  other = c;
  other.atmosphere.ozone_column_du = 301;
  EXPECT_NE(bake_input_hash(other, s), h);
  SkySource s2 = s;
  s2.version += "b";
  EXPECT_NE(bake_input_hash(c, s2), h);
  EXPECT_EQ(bake_input_hash(c, s), h);
}

// The reference source's version, which the input hash covers, is the solver's own: a change of
// the solver's method (kScatteringSolverVersion) or of its default tables makes a LUT stale.
TEST(Bake, ReferenceSourceVersionIsTheSolversVersion) {
  const std::string solver = reference_solver_version();
  EXPECT_NE(solver.find("v" + std::to_string(kScatteringSolverVersion) + " "), std::string::npos) << solver;
  EXPECT_NE(solver.find("r" + std::to_string(TableSizes{}.r) + " "), std::string::npos) << solver;
  EXPECT_EQ(reference_sky_source_version().rfind(solver, 0), 0u) << reference_sky_source_version();
  BakeConfig c = test::small_synthetic_config();
  c.source = SkySourceKind::kReference;
  EXPECT_EQ(make_sky_source(c).version, reference_sky_source_version());
}

std::string config_error(const std::string& yaml) {
  try {
    parse_bake_config(yaml, "grid.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BakeConfig, ParsesAndRefusesWithPositionAndKey) {
  const BakeConfig c = parse_bake_config(
      "layers_km: [0, 6, 12, 20, 30]\nturbidities: [1.5, 10]\nsun_zeniths_deg: [0, 90]\ndirections: thesis271\n"
      "source: synthetic\n",
      "grid.yaml");
  EXPECT_EQ(c.grid.layer_altitudes_m[4], 30000.0);
  EXPECT_EQ(c.directions, DirectionSet::kThesis271);
  EXPECT_EQ(config_error("layers_km: [0, 6]\nturbidities: [1.5, 10]\nsun_zeniths_deg: [0, 90, 45]\n"),
            "grid.yaml:3:26: sun_zeniths_deg[2]: the list must be strictly increasing");
  EXPECT_EQ(config_error("layers_km: [0, 6]\nturbidities: [1.5, high]\nsun_zeniths_deg: [0, 90]\n"),
            "grid.yaml:2:20: turbidities[1]: expected a number");
  EXPECT_NE(config_error("layers_km: [0, 6]\nturbidities: [1.5, 10]\n").find("sun_zeniths_deg: missing"),
            std::string::npos);
  EXPECT_NE(config_error("layers_km: [0, 6]\nturbidities: [1.5, 10]\nsun_zeniths_deg: [0, 90]\nsorce: x\n")
                .find("grid.yaml:4:1: sorce: unknown key"),
            std::string::npos);
  EXPECT_NE(config_error("layers_km: [0, 6\n").find("grid.yaml:"), std::string::npos);
  EXPECT_NE(config_error("layers_km: [0, 60]\nturbidities: [1.5, 10]\nsun_zeniths_deg: [0, 90]\n")
                .find("layers_km[1]: expected a value in"),
            std::string::npos);
}

}  // namespace
}  // namespace skyrender
