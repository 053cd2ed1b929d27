// The shared lighting: L0 = albedo / pi (E_sun max(0, n.s) V + E_sky (1 + n.up) / 2), its tables
// against the functions they tabulate.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "core/atmosphere/atmosphere.h"
#include "core/common/earth.h"
#include "core/common/math_constants.h"
#include "core/shade/lighting.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {


// A flat sky spectrum and no atmosphere for the sun: every term has a closed form.
Lighting analytic_lighting() {
  return Lighting([](double, double) { return Spectrum(1.0); }, [](double, double) { return Spectrum(0.01); });
}

TEST(Lighting, HorizontalSurfaceMatchesTheFormula) {
  const Lighting l = analytic_lighting();
  const Rgb e_sun = spectrum_to_rgb(solar_irradiance_W_m2_nm());
  const Rgb e_sky = spectrum_to_rgb(Spectrum(0.01));
  const glm::dvec3 p = earth::map_to_world(0, 0, 500);
  const double zenith = 60.0 * kPi / 180.0;
  const glm::dvec3 sun(std::sin(zenith), 0.0, std::cos(zenith));
  SurfacePoint s{p, earth::up(p), Rgb(0.2f), true};
  const Rgb l0 = l.radiance(s, sun);
  const Rgb expected = (e_sun * static_cast<float>(std::cos(zenith)) + e_sky) * static_cast<float>(0.2 / kPi);
  EXPECT_NEAR(l0.g / expected.g, 1.0, 1e-4);
  EXPECT_NEAR(l0.r / expected.r, 1.0, 1e-4);
  // In shadow only the sky remains.
  s.sun_visible = false;
  EXPECT_NEAR(l.radiance(s, sun).g, e_sky.g * 0.2 / kPi, 1e-4 * e_sky.g);
}

TEST(Lighting, TiltedSurfacesSeeLessSkyAndTheirOwnSunAngle) {
  const Lighting l = analytic_lighting();
  const glm::dvec3 p = earth::map_to_world(0, 0, 500);
  const glm::dvec3 sun = glm::normalize(glm::dvec3(1, 0, 1));
  const glm::dvec3 facing = sun;                      // a slope facing the sun: full irradiance
  const glm::dvec3 away = glm::normalize(glm::dvec3(-1, 0, 1));  // facing away: sky only, half of it
  const Rgb e_sun = spectrum_to_rgb(solar_irradiance_W_m2_nm());
  const Rgb e_sky = spectrum_to_rgb(Spectrum(0.01));
  const float k = static_cast<float>(1.0 / kPi);
  EXPECT_NEAR(l.radiance({p, facing, Rgb(1.0f), true}, sun).g, (e_sun.g + e_sky.g * 0.5f * (1.0f + std::sqrt(0.5f))) * k, 1e-3 * e_sun.g);
  EXPECT_NEAR(l.radiance({p, away, Rgb(1.0f), true}, sun).g, e_sky.g * 0.5f * (1.0f + std::sqrt(0.5f)) * k, 1e-3 * e_sky.g);
}

// The tables against the reference atmosphere's transmittance evaluated directly.
TEST(Lighting, TableMatchesTheSunTransmittanceItTabulates) {
  const Atmosphere atmosphere{AtmosphereParameters{}};
  const Lighting l([&](double r, double mu) { return atmosphere.transmittance_to_top(r, mu); }, [](double, double) { return Spectrum(0.0); });
  for (double altitude_m : {0.0, 750.0, 3000.0, 12000.0}) {
    for (double mu_s : {1.0, 0.5, 0.2, 0.05}) {
      const Rgb direct = spectrum_to_rgb(solar_irradiance_W_m2_nm() * atmosphere.transmittance_to_top(earth::kGroundRadius_m + altitude_m, mu_s));
      const Rgb table = l.sun_irradiance(altitude_m, mu_s);
      EXPECT_NEAR(table.g / direct.g, 1.0, 0.01) << "altitude " << altitude_m << " mu_s " << mu_s;
    }
  }
  // Below the horizon of the ground there is no sun.
  EXPECT_NEAR(l.sun_irradiance(0.0, -0.2).g, 0.0f, 1e-3f);
}

}  // namespace
}  // namespace skyrender

namespace skyrender {
namespace {

// The renderer's float form against the double one: the same table, float index arithmetic.
TEST(Lighting, FloatFormAgreesWithTheDoubleOne) {
  const Lighting l([](double r, double mu) { return Spectrum(std::exp(-0.1 / std::max(mu + 0.35, 0.01)) * (1.0 + 1e-6 * (r - earth::kGroundRadius_m))); },
                   [](double r, double mu) { return Spectrum(0.01 * (1.2 + mu) * (1.0 + 2e-6 * (r - earth::kGroundRadius_m))); });
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double alt = 20.0 + 97.0 * k;  // 20 m to 194 km: beyond the table's top too
    const double zenith = (k % 97) * (1.8 / 96.0);  // 0 to 103 deg
    const double az = k * 0.37;
    const glm::dvec3 p = earth::map_to_world(1000.0 * std::cos(az), 800.0 * std::sin(az), alt);
    const glm::dvec3 up = earth::up(p);
    const glm::dvec3 sun = glm::normalize(std::cos(zenith) * up + std::sin(zenith) * glm::normalize(glm::cross(up, glm::dvec3(0.3, 1.0, 0.0))));
    const glm::dvec3 n = glm::normalize(up + glm::dvec3(0.3 * std::sin(k * 1.3), 0.3 * std::cos(k * 0.7), 0.0));
    SurfacePoint s{p, n, Rgb(0.1f, 0.2f, 0.3f), k % 3 != 0};
    const Rgb d = l.radiance(s, sun);
    const Rgb f = l.radiance(static_cast<float>(earth::altitude_m(p)), glm::vec3(up), glm::vec3(n), s.albedo, s.sun_visible, glm::vec3(sun));
    ASSERT_TRUE(is_finite(f));
    for (const auto& [a, b] : {std::pair{d.r, f.r}, std::pair{d.g, f.g}, std::pair{d.b, f.b}})
      worst = std::max(worst, double(std::abs(a - b) / std::max(1e-6f, std::abs(a))));
  }
  EXPECT_LT(worst, 1e-3) << "worst relative difference";
}

}  // namespace
}  // namespace skyrender
