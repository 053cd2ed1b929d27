// The aerosol amount's two spellings (aerosol_amount.h) and the named aerosol types
// (aerosol_presets.h): the spec's sanity figure, exact round trips, the US 1976 column against the
// Atmosphere's own exact quadrature, and the Cornette-Shanks asymmetry against a quadrature of
// the phase function the solver uses.
#include <cmath>

#include <gtest/gtest.h>

#include "core/atmosphere/aerosol_amount.h"
#include "core/atmosphere/aerosol_presets.h"
#include "core/atmosphere/atmosphere.h"
#include "core/common/math_constants.h"

namespace skyrender {
namespace {

TEST(AerosolAmount, MolecularDepthIsTheSpecsSanityFigure) {
  // docs/spec/reference-atmosphere.md: tau_R(550) = 1.24062e-6 * 0.55^-4 * 8000 = 0.10846.
  EXPECT_NEAR(molecular_optical_depth_550(AtmosphereParameters{}), 0.10846, 5e-6);  // 0.1084621
}

TEST(AerosolAmount, TurbidityAndOpticalDepthConvertBothWays) {
  AtmosphereParameters p;
  const Atmosphere reference(p);
  for (double T : {1.0, 1.5, 2.0, 3.0, 6.0, 10.0, 20.0}) {
    p.turbidity = T;
    const double tau = aerosol_optical_depth_550(p);
    EXPECT_NEAR(tau, (T - 1.0) * 0.10846, 1e-5 * T);
    EXPECT_NEAR(turbidity_for_aerosol_optical_depth_550(p, tau), T, 1e-12 * T);
    // The Atmosphere holds the same depth (its coefficients are built from it).
    EXPECT_DOUBLE_EQ(reference.with_turbidity(T).aerosol_optical_depth_550(), tau);
  }
  // A sun photometer's 0.07 at 550 nm is a clear day, T = 1 + 0.07 / 0.10846.
  EXPECT_NEAR(turbidity_for_aerosol_optical_depth_550(p, 0.07), 1.6454, 1e-4);
}

TEST(AerosolAmount, Us1976ColumnMatchesTheAtmospheresExactQuadrature) {
  AtmosphereParameters p;
  p.molecular_profile = MolecularProfile::kUs1976;
  const Atmosphere a(p);
  const double column_m = a.columns(p.ground_radius_m, 1.0, p.top_radius_m - p.ground_radius_m).molecular_m;
  const double beta_550 = p.rayleigh_beta_1um_per_m * std::pow(0.55, -4.0);
  EXPECT_NEAR(molecular_optical_depth_550(p), beta_550 * column_m, 1e-9 * beta_550 * column_m);
  // And it differs from the exponential profile's H_R (the two profiles are not the same air).
  EXPECT_GT(std::abs(molecular_optical_depth_550(p) - 0.10846), 1e-3);
}

// <cos theta> of the solver's aerosol phase function by Gauss-Legendre-free brute force: the
// midpoint rule over 200 000 cosines (the phase is smooth in cos for g <= 0.95).
double asymmetry_by_quadrature(double g) {
  AtmosphereParameters p;
  p.aerosol_g = g;
  const Atmosphere a(p);
  const int n = 200000;
  double norm = 0.0, mean = 0.0;
  for (int i = 0; i < n; ++i) {
    const double c = -1.0 + (i + 0.5) * 2.0 / n;
    const double w = a.aerosol_phase(c) * 2.0 * kPi * 2.0 / n;  // dw = 2 pi dcos
    norm += w;
    mean += w * c;
  }
  EXPECT_NEAR(norm, 1.0, 1e-4) << "g " << g;  // the phase function is normalised
  return mean / norm;
}

TEST(AerosolPresets, CornetteShanksAsymmetryIsThePhaseFunctionsMeanCosine) {
  for (double g : {0.0, 0.647, 0.8})
    EXPECT_NEAR(cornette_shanks_asymmetry(g), asymmetry_by_quadrature(g), 2e-5) << "g " << g;
  EXPECT_NEAR(cornette_shanks_asymmetry(0.8), 0.843636, 1e-6);
  EXPECT_GT(cornette_shanks_asymmetry(0.5), 0.5);  // a Mie asymmetry parameter is not a CS g
}

TEST(AerosolPresets, GForAsymmetryInvertsIt) {
  for (double g : {0.0, 0.1, 0.5, 0.7, 0.8, 0.95, 0.99}) EXPECT_NEAR(cornette_shanks_g_for_asymmetry(cornette_shanks_asymmetry(g)), g, 1e-10);
}

TEST(AerosolPresets, ReferencePresetIsTheReferenceAtmosphere) {
  const AerosolPreset* r = find_aerosol_preset("reference");
  ASSERT_NE(r, nullptr);
  const AtmosphereParameters d;
  EXPECT_EQ(r->angstrom_alpha, d.angstrom_alpha);
  EXPECT_EQ(r->single_scattering_albedo, d.aerosol_single_scattering_albedo);
  EXPECT_EQ(r->aerosol_g, d.aerosol_g);
  EXPECT_EQ(r->turbidity, d.turbidity);
}

TEST(AerosolPresets, EveryTypeIsInTheLoadersRanges) {
  ASSERT_GE(aerosol_presets().size(), 6u);
  for (const AerosolPreset& t : aerosol_presets()) {
    // The ranges of core/config/atmosphere_block.cpp (a preset must be a block a user could write).
    EXPECT_GE(t.angstrom_alpha, 0.0) << t.name;
    EXPECT_LE(t.angstrom_alpha, 4.0) << t.name;
    EXPECT_GT(t.single_scattering_albedo, 0.5) << t.name;
    EXPECT_LE(t.single_scattering_albedo, 1.0) << t.name;
    EXPECT_GT(t.optical_depth_550, 0.0) << t.name;
    EXPECT_LT(t.optical_depth_550, 19.0 * 0.10846) << t.name;
    EXPECT_NEAR(cornette_shanks_asymmetry(t.aerosol_g), t.asymmetry_parameter, 1e-9) << t.name;
    EXPECT_LT(t.aerosol_g, t.asymmetry_parameter) << t.name;
    EXPECT_EQ(find_aerosol_preset(t.name), &t);
  }
  EXPECT_EQ(find_aerosol_preset("urbn"), nullptr);
}

}  // namespace
}  // namespace skyrender
