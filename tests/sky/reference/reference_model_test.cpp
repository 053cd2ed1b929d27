// The `reference` model behind the AtmosphereModel interface: names, refusals, prepare(), and
// the per-frame view table against the exact spectral answers.
#include "core/common/math_constants.h"
#include "core/sky/reference/reference_model.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include "core/common/error.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

// Coarse tables (consistency, not accuracy, is tested here), cached on disk in the build tree:
// ctest runs every test in its own process, and each would otherwise precompute the same tables.
ReferenceModelSettings coarse() {
  ReferenceModelSettings s;
  s.resolution_scale = 0.6;
  s.cache_dir = SKYRENDER_TEST_TABLE_CACHE_DIR;
  return s;
}

glm::dvec3 direction(double theta_deg, double phi_deg) {
  return {std::sin(theta_deg * kDegToRad) * std::cos(phi_deg * kDegToRad), std::sin(theta_deg * kDegToRad) * std::sin(phi_deg * kDegToRad),
          std::cos(theta_deg * kDegToRad)};
}

TEST(ReferenceModel, NameRangeAndRefusals) {
  ReferenceModel m(AtmosphereParameters{}, coarse());
  EXPECT_EQ(m.name(), "reference");
  EXPECT_FALSE(m.valid_range().empty());
  EXPECT_FALSE(m.refuse({0.0, 0.0}).has_value());
  EXPECT_FALSE(m.refuse({60000.0, 96.0 * kDegToRad}).has_value());
  EXPECT_TRUE(m.refuse({60001.0, 0.0}).has_value());
  EXPECT_TRUE(m.refuse({-1.0, 0.0}).has_value());
  EXPECT_TRUE(m.refuse({1000.0, 96.5 * kDegToRad}).has_value());
  AtmosphereParameters thin;
  thin.turbidity = 0.5;  // below 1: no atmosphere has less aerosol than none
  EXPECT_THROW(ReferenceModel(thin, coarse()), InputError);
  EXPECT_THROW(m.prepare({1000.0, 97.0 * kDegToRad}), InputError);
  EXPECT_TRUE(make_reference_model(AtmosphereParameters{}, coarse()) != nullptr);
}

// Provenance (frame metadata, run.json): the solver's version and settings and the atmosphere,
// not the turbidity (per frame in the metadata); it changes when any of them does.
TEST(ReferenceModel, IdentityNamesTheSolverAndChangesWithTheAtmosphere) {
  const ReferenceModel a(AtmosphereParameters{}, coarse());
  EXPECT_NE(a.identity().find(reference_solver_version()), std::string::npos) << a.identity();
  AtmosphereParameters hazier;
  hazier.turbidity = 7.0;
  EXPECT_EQ(ReferenceModel(hazier, coarse()).identity(), a.identity());
  AtmosphereParameters other;
  other.aerosol_g = 0.7;
  EXPECT_NE(ReferenceModel(other, coarse()).identity(), a.identity());
  ReferenceModelSettings orders = coarse();
  orders.scattering_orders = 2;
  EXPECT_NE(ReferenceModel(AtmosphereParameters{}, orders).identity(), a.identity());
}

// Which prepare() rebuilds, not what it builds: small view tables (their size changes nothing here;
// at the default size the three tables were most of this test's 81 s under the sanitizers).
TEST(ReferenceModel, PrepareRebuildsOnlyWhenConditionsChange) {
  ReferenceModelSettings small = coarse();
  small.view_table = {24, 8, 24, 8};
  ReferenceModel m(AtmosphereParameters{}, small);
  const SkyConditions a{2000.0, 40 * kDegToRad};
  EXPECT_TRUE(m.prepare(a));
  EXPECT_FALSE(m.prepare(a));
  EXPECT_EQ(m.rebuild_count(), 1u);
  const ReferenceSolver* solver = &m.solver();
  SkyConditions b = a;
  b.observer_altitude_m = 2500.0;
  EXPECT_TRUE(m.prepare(b));  // a new view table; the solver's tables are kept
  EXPECT_TRUE(m.prepare(a));
  EXPECT_EQ(&m.solver(), solver);
  EXPECT_EQ(m.rebuild_count(), 3u);
  // The turbidity is the atmosphere's, fixed when the model is built.
  AtmosphereParameters hazy;
  hazy.turbidity = 5.0;
  ReferenceModelSettings tiny = small;
  tiny.resolution_scale = 0.25;  // only the solver's atmosphere is checked here
  ReferenceModel h(hazy, tiny);
  h.prepare(a);
  EXPECT_DOUBLE_EQ(h.solver().atmosphere().turbidity(), 5.0);
  EXPECT_DOUBLE_EQ(m.solver().atmosphere().turbidity(), 3.0);
}

// Per-pixel answers from the view table against spectrum_to_rgb of the exact spectra: luminance
// within 2 % (1 % RMS) over the sky and the ground, and mirror symmetric about the sun's plane.
TEST(ReferenceModel, ViewTableMatchesExactSpectra) {
  ReferenceModel m(AtmosphereParameters{}, coarse());
  ASSERT_TRUE(m.prepare({3000.0, 60 * kDegToRad}));
  double sum2 = 0.0;
  int n = 0;
  for (double th = 1.3; th < 180.0; th += 7.1) {
    for (double ph = 2.1; ph < 360.0; ph += 23.7) {
      const glm::dvec3 v = direction(th, ph);
      const Rgb table = m.sky_radiance(v);
      const Rgb exact = spectrum_to_rgb(*m.sky_spectrum(v));
      const double e = luminance(table) / luminance(exact) - 1.0;
      EXPECT_NEAR(e, 0.0, 0.02) << th << " " << ph;
      sum2 += e * e;
      ++n;
      const Rgb mirrored = m.sky_radiance({v.x, -v.y, v.z});
      EXPECT_EQ(mirrored, table);
      // Aerial perspective of a 4 km segment.
      const SegmentLight s = m.segment(v, 4000.0);
      const SegmentSpectrum ss = *m.segment_spectrum(v, 4000.0);
      EXPECT_NEAR(luminance(s.inscatter) / luminance(spectrum_to_rgb(ss.inscatter)), 1.0, 0.02) << th << " " << ph;
      EXPECT_NEAR(s.transmittance.g, rgb_transmittance(ss.transmittance).g, 2e-3) << th << " " << ph;
    }
  }
  EXPECT_LT(std::sqrt(sum2 / n), 0.01);
}

// The view table's nodes are computed as look-ups read them (view_table.h): the same bits as the
// table filled at once, whatever reads first and on however many threads; a frame that sees part
// of the sphere computes only part of it; a moved observer's table is that observer's, not a mix.
TEST(ReferenceModel, LazyViewTableGivesTheBitsOfTheFilledOne) {
  ReferenceModelSettings s = coarse();
  ReferenceModel m(AtmosphereParameters{}, s);
  m.prepare({3000.0, 60 * kDegToRad});
  const ReferenceSolver& solver = m.solver();
  const ViewTableSizes sizes{32, 12, 24, 12};
  std::vector<glm::dvec3> views;
  for (double th = 0.7; th < 180.0; th += 3.3)
    for (double ph = 1.1; ph < 360.0; ph += 11.9) views.push_back(direction(th, ph));
  for (const double altitude_m : {3000.0, 11000.0}) {
    ViewTable filled(solver, altitude_m, 60 * kDegToRad, sizes);
    filled.fill();
    EXPECT_EQ(filled.radiances_computed(), filled.node_count());
    EXPECT_EQ(filled.distance_sets_computed(), filled.node_count());
    // Lazy, read from many threads at once, after a first observer elsewhere (memory reused).
    ViewTable lazy(solver, 500.0, 85 * kDegToRad, sizes);
    lazy.sky_radiance(direction(80.0, 30.0));
    lazy.move_observer(altitude_m, 60 * kDegToRad);
    EXPECT_EQ(lazy.radiances_computed(), 0u);
    EXPECT_EQ(lazy.distance_sets_computed(), 0u);
    std::vector<Rgb> sky(views.size()), in(views.size()), tr(views.size());
    tbb::parallel_for(std::size_t{0}, views.size(), [&](std::size_t i) {
      sky[i] = lazy.sky_radiance(views[i]);
      const SegmentLight seg = lazy.segment(views[i], 7000.0);
      in[i] = seg.inscatter, tr[i] = seg.transmittance;
    });
    for (std::size_t i = 0; i < views.size(); ++i) {
      ASSERT_EQ(sky[i], filled.sky_radiance(views[i])) << altitude_m << " view " << i;
      const SegmentLight seg = filled.segment(views[i], 7000.0);
      ASSERT_EQ(in[i], seg.inscatter) << altitude_m << " view " << i;
      ASSERT_EQ(tr[i], seg.transmittance) << altitude_m << " view " << i;
    }
  }
  // A camera's cone (40 deg around the horizontal, 90 deg from the sun) reads a small part; sky
  // reads compute radiances only, segment reads distances only.
  ViewTable cone(solver, 3000.0, 60 * kDegToRad, sizes);
  for (double th = 70.0; th <= 110.0; th += 0.5)
    for (double ph = 70.0; ph <= 110.0; ph += 0.5) cone.sky_radiance(direction(th, ph));
  EXPECT_GT(cone.radiances_computed(), 0u);
  EXPECT_LT(cone.radiances_computed(), cone.node_count() / 4);
  EXPECT_EQ(cone.distance_sets_computed(), 0u);
  cone.segment(direction(95.0, 90.0), 5000.0);
  EXPECT_GT(cone.distance_sets_computed(), 0u);
  EXPECT_LE(cone.distance_sets_computed(), 4u);
}

// The float collapses of the tables (rgb_collapse.h) against the double definitions, on spectra
// from flat to steep (sky-blue, sunset-red, deep transmittances).
TEST(ReferenceModel, FloatRgbCollapsesMatchTheDoubleOnes) {
  // No loss is exactly no loss (a zero-length segment), not 1 to rounding.
  EXPECT_EQ(rgb_transmittance_f(FloatSpectrum(1.0f)), Rgb(1.0f));
  for (double slope : {-4.0, -1.0, 0.0, 2.0}) {
    for (double depth : {0.01, 0.5, 3.0, 12.0}) {
      Spectrum L, T;
      for (std::size_t i = 0; i < kSpectrumSamples; ++i) {
        const double x = std::pow(wavelength_nm(i) / 550.0, slope);
        L[i] = 0.02 * x;
        T[i] = std::exp(-depth * x);
      }
      const Rgb l = spectrum_to_rgb(L), lf = rgb_radiance_f(FloatSpectrum(L));
      const Rgb t = rgb_transmittance(T), tf = rgb_transmittance_f(FloatSpectrum(T));
      for (int c = 0; c < 3; ++c) {
        const float lc = c == 0 ? l.r : c == 1 ? l.g : l.b, lfc = c == 0 ? lf.r : c == 1 ? lf.g : lf.b;
        const float tc = c == 0 ? t.r : c == 1 ? t.g : t.b, tfc = c == 0 ? tf.r : c == 1 ? tf.g : tf.b;
        EXPECT_NEAR(lfc, lc, 1e-5 * std::abs(luminance(l)) + 1e-12) << slope << " " << depth << " channel " << c;
        EXPECT_NEAR(tfc, tc, 1e-5 * std::max(tc, 1e-6f)) << slope << " " << depth << " channel " << c;
      }
    }
  }
}

TEST(ReferenceModel, RgbTransmittanceOfSunlitWhite) {
  const Rgb one = rgb_transmittance(Spectrum(1.0));
  EXPECT_NEAR(one.r, 1.0f, 1e-6f);
  EXPECT_NEAR(one.g, 1.0f, 1e-6f);
  EXPECT_NEAR(one.b, 1.0f, 1e-6f);
  const Rgb half = rgb_transmittance(Spectrum(0.5));
  EXPECT_NEAR(half.g, 0.5f, 1e-6f);
  Spectrum blue_loss;
  for (std::size_t i = 0; i < kSpectrumSamples; ++i) blue_loss[i] = std::exp(-0.5 * std::pow(wavelength_nm(i) / 550.0, -4.0));
  const Rgb t = rgb_transmittance(blue_loss);
  EXPECT_LT(t.b, t.g);
  EXPECT_LT(t.g, t.r);
}

}  // namespace
}  // namespace skyrender
