// The shared lighting: L0 = albedo / pi (E_sun max(0, n.s) V + E_sky (1 + n.up) / 2), its tables
// against the functions they tabulate.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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

// The renderer's lanes against the double form: the same table, float index arithmetic on lanes;
// and the same bits whichever lane of a batch a point takes.
TEST(Lighting, LanesAgreeWithTheDoubleForm) {
  const Lighting l([](double r, double mu) { return Spectrum(std::exp(-0.1 / std::max(mu + 0.35, 0.01)) * (1.0 + 1e-6 * (r - earth::kGroundRadius_m))); },
                   [](double r, double mu) { return Spectrum(0.01 * (1.2 + mu) * (1.0 + 2e-6 * (r - earth::kGroundRadius_m))); });
  double worst = 0.0;
  std::vector<Rgb> first;
  for (const glm::dvec3 sun_dir : {glm::dvec3(0.4, 0.2, 0.6), glm::dvec3(0.9, -0.3, 0.05), glm::dvec3(-0.2, 0.5, -0.1)}) {
    const glm::dvec3 sun = glm::normalize(sun_dir);  // one sun for a batch, as a tile has
    for (int pass = 0; pass < 2; ++pass) {  // the second pass takes the points in reverse lane order
      SurfaceLanes s;
      std::vector<Rgb> expected;
      const int n = 250;  // not a multiple of the lanes: the padding copies the last point
      for (int i = 0; i < n; ++i) {
        const int k = pass == 0 ? i : n - 1 - i;
        const double alt = 20.0 + 97.0 * 3 * k;  // 20 m to 72 km: beyond the table's top too
        const double az = k * 0.37;
        const glm::dvec3 p = earth::map_to_world(90e3 * std::cos(az), 70e3 * std::sin(az), alt);
        const glm::dvec3 up = earth::up(p);
        const glm::dvec3 nrm = glm::normalize(up + glm::dvec3(0.3 * std::sin(k * 1.3), 0.3 * std::cos(k * 0.7), 0.0));
        const SurfacePoint sp{p, nrm, Rgb(0.1f, 0.2f, 0.3f), k % 3 != 0};
        expected.push_back(l.radiance(sp, sun));
        s.altitude_m[i] = static_cast<float>(earth::altitude_m(p));
        s.up_x[i] = float(up.x), s.up_y[i] = float(up.y), s.up_z[i] = float(up.z);
        s.normal_x[i] = float(nrm.x), s.normal_y[i] = float(nrm.y), s.normal_z[i] = float(nrm.z);
        s.albedo_r[i] = sp.albedo.r, s.albedo_g[i] = sp.albedo.g, s.albedo_b[i] = sp.albedo.b;
        s.sun_visible[i] = sp.sun_visible ? 1.0f : 0.0f;
      }
      s.count = n;
      for (int i = n; i < SurfaceLanes::kCapacity; ++i) {
        s.altitude_m[i] = s.altitude_m[n - 1], s.up_x[i] = s.up_x[n - 1], s.up_y[i] = s.up_y[n - 1], s.up_z[i] = s.up_z[n - 1];
        s.normal_x[i] = s.normal_x[n - 1], s.normal_y[i] = s.normal_y[n - 1], s.normal_z[i] = s.normal_z[n - 1];
        s.albedo_r[i] = s.albedo_r[n - 1], s.albedo_g[i] = s.albedo_g[n - 1], s.albedo_b[i] = s.albedo_b[n - 1];
        s.sun_visible[i] = s.sun_visible[n - 1];
      }
      float r[SurfaceLanes::kCapacity], g[SurfaceLanes::kCapacity], b[SurfaceLanes::kCapacity];
      l.radiance_lanes(s, glm::vec3(sun), r, g, b);
      for (int i = 0; i < n; ++i) {
        const Rgb f{r[i], g[i], b[i]}, d = expected[static_cast<std::size_t>(i)];
        ASSERT_TRUE(is_finite(f)) << i;
        for (const auto& [a, c] : {std::pair{d.r, f.r}, std::pair{d.g, f.g}, std::pair{d.b, f.b}})
          worst = std::max(worst, double(std::abs(a - c) / std::max(1e-6f, std::abs(a))));
        if (pass == 0) first.push_back(f);
        else EXPECT_EQ(f, first[first.size() - n + static_cast<std::size_t>(n - 1 - i)]) << "point " << n - 1 - i << " in lane " << i;
      }
    }
  }
  EXPECT_LT(worst, 1e-3) << "worst relative difference";
}

// Lanes that all fall in one cell of the sun/sky table take the shared-cell blend
// (SunSkyTable::lookup_lanes): the same bits as when the same points share their vector with
// points of other cells.
TEST(Lighting, LanesInOneTableCellGiveTheBitsOfMixedLanes) {
  const Lighting l([](double r, double mu) { return Spectrum(std::exp(-0.1 / std::max(mu + 0.35, 0.01)) * (1.0 + 1e-6 * (r - earth::kGroundRadius_m))); },
                   [](double r, double mu) { return Spectrum(0.01 * (1.2 + mu) * (1.0 + 2e-6 * (r - earth::kGroundRadius_m))); });
  const glm::vec3 sun = glm::normalize(glm::vec3(0.4f, 0.2f, 0.6f));
  // Point k of 128: groups of eight neighbours (0.1 m and 1e-5 in up apart) around 16 places.
  auto place = [](SurfaceLanes& s, int lane, int k, bool far) {
    const int g = k / 8, m = k % 8;
    const float alt = far ? 30000.0f + 700.0f * k : 500.0f + 1700.0f * g + 0.1f * m;
    const glm::vec3 up = glm::normalize(glm::vec3(0.05f * g + 1e-5f * m, 0.02f * g, 1.0f));
    s.altitude_m[lane] = alt;
    s.up_x[lane] = up.x, s.up_y[lane] = up.y, s.up_z[lane] = up.z;
    s.normal_x[lane] = up.x, s.normal_y[lane] = up.y, s.normal_z[lane] = up.z;
    s.albedo_r[lane] = 0.1f, s.albedo_g[lane] = 0.2f, s.albedo_b[lane] = 0.3f;
    s.sun_visible[lane] = 1.0f;
  };
  SurfaceLanes together, mixed;
  together.count = 128;
  for (int k = 0; k < 128; ++k) place(together, k, k, false);
  for (int i = 128; i < SurfaceLanes::kCapacity; ++i) place(together, i, 127, false);
  mixed.count = 256;
  for (int k = 0; k < 128; ++k) place(mixed, 2 * k, k, false), place(mixed, 2 * k + 1, k, true);
  float r1[SurfaceLanes::kCapacity], g1[SurfaceLanes::kCapacity], b1[SurfaceLanes::kCapacity];
  float r2[SurfaceLanes::kCapacity], g2[SurfaceLanes::kCapacity], b2[SurfaceLanes::kCapacity];
  l.radiance_lanes(together, sun, r1, g1, b1);
  l.radiance_lanes(mixed, sun, r2, g2, b2);
  for (int k = 0; k < 128; ++k) {
    ASSERT_GT(r1[k], 0.0f) << k;
    EXPECT_EQ(Rgb(r1[k], g1[k], b1[k]), Rgb(r2[2 * k], g2[2 * k], b2[2 * k])) << "point " << k;
  }
}

}  // namespace
}  // namespace skyrender
