// The `reference` model behind the AtmosphereModel interface: names, refusals, prepare(), and
// the per-frame view table against the exact spectral answers.
#include "core/common/math_constants.h"
#include "core/sky/reference/reference_model.h"

#include <cmath>

#include <gtest/gtest.h>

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
