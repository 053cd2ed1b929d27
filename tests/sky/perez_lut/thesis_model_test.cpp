// The `thesis` model on a LUT baked from exact Perez skies (the synthetic source): it reproduces
// them at the layers, rebuilds only when the conditions change, and is finite at the hard cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/common/earth.h"
#include "core/common/math_constants.h"
#include "core/spectral/gamut.h"
#include "core/sky/perez_lut/lut_file.h"
#include "core/sky/perez_lut/musgrave_transparency.h"
#include "core/sky/perez_lut/sky_directions.h"
#include "core/bake/synthetic_sky_model.h"
#include "core/sky/perez_lut/thesis_model.h"
#include "tests/sky/perez_lut/test_lut.h"

namespace skyrender {
namespace {

constexpr double kDeg = kPi / 180.0;

AtmosphereParameters with_turbidity(double turbidity) {
  AtmosphereParameters a;
  a.turbidity = turbidity;
  return a;
}

ThesisModel make_model(AltitudeInterpolation s = AltitudeInterpolation::kLogLuminance, double turbidity = 3.0) {
  return ThesisModel(test::small_synthetic_lut(), with_turbidity(turbidity), s, "synthetic.lut");
}

glm::dvec3 dir(double zenith_deg, double azimuth_deg) { return to_sun_frame({zenith_deg * kDeg, azimuth_deg * kDeg}); }

TEST(ThesisModel, ReproducesTheSourceSkyAtLayerAltitudesAndCellConditions) {
  for (AltitudeInterpolation s : {AltitudeInterpolation::kLagrange, AltitudeInterpolation::kLogLuminance}) {
    struct Case {
      SkyConditions c;
      double turbidity;
    };
    for (const Case& k : {Case{{0.0, 30 * kDeg}, 3.0}, Case{{12000.0, 60 * kDeg}, 6.0}, Case{{30000.0, 80 * kDeg}, 1.5}}) {
      const SkyConditions c = k.c;
      ThesisModel m = make_model(s, k.turbidity);
      auto source = make_synthetic_sky_model(k.turbidity, 0.0);
      m.prepare(c);
      source->prepare(c);
      for (double zen : {0.0, 20.0, 45.0, 70.0, 85.0})
        for (double az : {0.0, 60.0, 180.0}) {
          const Yxy ours = m.sky_yxy_direct(dir(zen, az));
          const Yxy truth = to_Yxy(to_xyz(source->sky_radiance(dir(zen, az))));
          EXPECT_NEAR(ours.Y / truth.Y, 1.0, 1e-5) << to_string(s) << " h=" << c.observer_altitude_m << " " << zen;
          EXPECT_NEAR(ours.x, truth.x, 1e-5);
          // The texture is bilinear over 1.4 deg texels: within 2 % away from the sun.
          if (angle_to_sun_rad(dir(zen, az), c.sun_zenith_rad) > 10 * kDeg) {
            EXPECT_NEAR(luminance(m.sky_radiance(dir(zen, az))) / truth.Y, 1.0, 0.02) << zen << " " << az;
          }
        }
    }
  }
}

TEST(ThesisModel, DoesNotRebuildWhenNothingChanged) {
  ThesisModel m = make_model();
  const SkyConditions c{5000.0, 40 * kDeg};
  EXPECT_TRUE(m.prepare(c));
  EXPECT_EQ(m.rebuild_count(), 1u);
  EXPECT_FALSE(m.prepare(c));
  EXPECT_FALSE(m.prepare(c));
  EXPECT_EQ(m.rebuild_count(), 1u);
  for (SkyConditions changed : {SkyConditions{5001.0, 40 * kDeg}, SkyConditions{5001.0, 41 * kDeg},
                                SkyConditions{5002.0, 41 * kDeg}}) {
    EXPECT_TRUE(m.prepare(changed));
    EXPECT_FALSE(m.prepare(changed));
  }
  EXPECT_EQ(m.rebuild_count(), 4u);
}

TEST(ThesisModel, FiniteAtTheHardCases) {
  for (AltitudeInterpolation s : {AltitudeInterpolation::kLagrange, AltitudeInterpolation::kLogLuminance}) {
    for (double h : {0.0, 3000.0, 30000.0})
      for (double sun : {0.0, 89.9, 90.0})
        for (double T : {1.5, 10.0}) {
          ThesisModel m = make_model(s, T);
          const SkyConditions c{h, sun * kDeg};
          ASSERT_FALSE(m.refuse(c).has_value()) << *m.refuse(c);
          m.prepare(c);
          for (const glm::dvec3& v : {glm::dvec3{0, 0, 1}, glm::dvec3{0, 0, -1}, glm::dvec3{1, 0, 0}, glm::dvec3{0, 1, 0},
                                      glm::dvec3{-1, 0, 0}, dir(90.0 + 5.56, 0.0), dir(90 + 1e-9, 180.0),
                                      glm::dvec3{std::sin(sun * kDeg), 0.0, std::cos(sun * kDeg)}}) {
            const Rgb sky = m.sky_radiance(v);
            EXPECT_TRUE(is_finite(sky) && sky.r >= 0 && sky.g >= 0 && sky.b >= 0) << h << " " << sun << " " << T;
            for (double d : {0.0, 1e-9, 1.0, 1e4, 3e5, 1e7}) {
              const SegmentLight seg = m.segment(v, d);
              EXPECT_TRUE(is_finite(seg.transmittance) && is_finite(seg.inscatter)) << h << " " << d;
              EXPECT_GE(seg.transmittance.r, 0.0f);
              EXPECT_LE(seg.transmittance.b, 1.0f);
            }
          }
        }
  }
}

// Provenance (frame metadata, run.json): the identity names the LUT file, its format version,
// input hash, checksum and solver, and differs between two LUTs.
TEST(ThesisModel, IdentityNamesTheLutAndChangesWithIt) {
  const std::string path = std::string(SKYRENDER_SOURCE_DIR) + "/configs/lut/default.lut";
  const ThesisLut shipped = read_lut(path);
  const ThesisModel a(shipped, AtmosphereParameters{}, AltitudeInterpolation::kLogLuminance, path);
  const ThesisModel b = make_model();
  char input[24];
  std::snprintf(input, sizeof input, "0x%016llx", static_cast<unsigned long long>(shipped.input_hash));
  EXPECT_NE(a.identity().find("default.lut"), std::string::npos) << a.identity();
  EXPECT_NE(a.identity().find(input), std::string::npos) << a.identity();
  EXPECT_NE(a.identity().find(shipped.solver_version), std::string::npos) << a.identity();
  EXPECT_EQ(a.identity().find(SKYRENDER_SOURCE_DIR), std::string::npos) << "no absolute path: " << a.identity();
  EXPECT_NE(a.identity(), b.identity());
  ThesisLut changed = shipped;
  changed.cells[0].zenith_Y_cd_m2 *= 1.0 + 1e-12;  // one value of one cell: another checksum
  const ThesisModel c(changed, AtmosphereParameters{}, AltitudeInterpolation::kLogLuminance, path);
  EXPECT_NE(a.identity(), c.identity());
}

TEST(ThesisModel, FiniteAtTheHardCasesOnTheShippedLut) {
  // The real fits (the shipped LUT, baked from the reference solver), twilight included.
  const std::string path = std::string(SKYRENDER_SOURCE_DIR) + "/configs/lut/default.lut";
  for (AltitudeInterpolation s : {AltitudeInterpolation::kLagrange, AltitudeInterpolation::kLogLuminance}) {
    const ThesisLut lut = read_lut(path);
    for (double h : {0.0, 9000.0, 30000.0})
      for (double sun : {0.0, 90.0, 96.0})
        for (double T : {1.5, 10.0}) {
          ThesisModel m(lut, with_turbidity(T), s, path);
          const SkyConditions c{h, sun * kDeg};
          ASSERT_FALSE(m.refuse(c).has_value());
          m.prepare(c);
          for (int row = 0; row < SkyTexture::kRows; ++row)
            for (int col = 0; col < SkyTexture::kCols; ++col) {
              const Rgb t = m.texture().at(row, col);
              ASSERT_TRUE(is_finite(t) && t.r >= 0 && t.g >= 0 && t.b >= 0) << h << " " << sun << " " << T;
            }
          for (const glm::dvec3& v : {glm::dvec3{0, 0, 1}, glm::dvec3{0, 0, -1}, glm::dvec3{1, 0, 0}, dir(90.0 + 5.56, 0.0)}) {
            const SegmentLight seg = m.segment(v, 5e4);
            EXPECT_TRUE(is_finite(seg.transmittance) && is_finite(seg.inscatter));
          }
        }
  }
}

TEST(ThesisModel, DegenerateViewsStayFinite) {
  ThesisModel m = make_model();
  m.prepare({2000.0, 30 * kDeg});
  const double nan = std::nan("");
  for (const glm::dvec3& v : {glm::dvec3{0, 0, 0}, glm::dvec3{nan, 0, 1}, glm::dvec3{0, 0, nan}, glm::dvec3{3, 4, 12}}) {
    EXPECT_TRUE(is_finite(m.sky_radiance(v)));
    const SegmentLight seg = m.segment(v, 1000.0);
    EXPECT_TRUE(is_finite(seg.transmittance) && is_finite(seg.inscatter));
  }
  const SegmentLight nan_length = m.segment({0, 0, 1}, nan);
  EXPECT_EQ(nan_length.transmittance, Rgb(1.0f));
}

TEST(ThesisModel, ZeroLengthSegmentIsTransparent) {
  ThesisModel m = make_model();
  m.prepare({2000.0, 30 * kDeg});
  const SegmentLight seg = m.segment(dir(100, 0), 0.0);
  EXPECT_EQ(seg.transmittance, Rgb(1.0f));
  EXPECT_EQ(seg.inscatter, Rgb(0.0f));
}

TEST(ThesisModel, SegmentIsBeersLawWithTheSkyColour) {
  ThesisModel m = make_model();
  const AtmosphereParameters a;
  m.prepare({0.0, 30 * kDeg});
  // A horizontal 1 km segment at the ground rises dz = d^2 / (2 R) = 0.0786 m, so the mean density
  // of each constituent is 1 - dz / (2 H) to 1e-12, and tau = sum eps0 d (1 - dz / (2 H)).
  const glm::dvec3 v = dir(90, 90);
  const SegmentLight seg = m.segment(v, 1000.0);
  const ExponentialConstituent r = rayleigh_extinction(a), ae = aerosol_extinction(a, 3.0);
  const double dz = 1000.0 * 1000.0 / (2.0 * earth::kGroundRadius_m);
  const double tau_g = 1000.0 * (r.eps0_per_m[1] * (1.0 - dz / (2.0 * r.scale_height_m)) +
                                 ae.eps0_per_m[1] * (1.0 - dz / (2.0 * ae.scale_height_m)));
  EXPECT_NEAR(seg.transmittance.g, std::exp(-tau_g), 1e-7);
  EXPECT_NEAR(seg.inscatter.g, (1.0f - seg.transmittance.g) * m.sky_radiance(v).g, 1e-4 * m.sky_radiance(v).g);
  // Blue is extinguished more than red.
  EXPECT_LT(seg.transmittance.b, seg.transmittance.r);
  // A segment going up loses less than the same length horizontally; down, more.
  EXPECT_GT(m.segment(dir(0, 0), 1000.0).transmittance.g, seg.transmittance.g);
}

// Below the horizontal the segment fades to the sky mirrored about the horizontal (the haze in
// front of the ground), not to the geometric horizon's colour.
TEST(ThesisModel, BelowTheHorizontalTheSegmentFadesToTheMirroredSky) {
  ThesisModel m = make_model();
  m.prepare({3000.0, 70 * kDeg});
  for (double zenith : {95.0, 120.0, 170.0}) {
    const SegmentLight seg = m.segment(dir(zenith, 40), 5000.0);
    const Rgb mirrored = m.sky_radiance(dir(180.0 - zenith, 40));
    EXPECT_NEAR(seg.inscatter.g, (1.0f - seg.transmittance.g) * mirrored.g, 1e-4 * mirrored.g) << zenith;
  }
}

TEST(ThesisModel, RefusesConditionsOutsideTheLut) {
  ThesisModel m = make_model();
  EXPECT_TRUE(m.refuse({31000.0, 0.0}).has_value());
  EXPECT_TRUE(make_model(AltitudeInterpolation::kLogLuminance, 1.2).refuse({0.0, 0.0}).has_value());  // turbidity below the LUT
  EXPECT_FALSE(make_model(AltitudeInterpolation::kLogLuminance, 10.0).refuse({0.0, 0.0}).has_value());
  EXPECT_TRUE(m.refuse({0.0, 95 * kDeg}).has_value());
  EXPECT_FALSE(m.refuse({0.0, 90 * kDeg}).has_value());
  EXPECT_NE(m.valid_range().find("turbidity 1.5 to 10"), std::string::npos) << m.valid_range();
}

TEST(Gamut, DesaturatesTowardLuminanceKeepingIt) {
  const Rgb out_of_gamut{-0.2f, 0.5f, 1.5f};
  const Rgb in = desaturate_into_gamut(out_of_gamut);
  EXPECT_GE(in.r, 0.0f);
  EXPECT_NEAR(in.r, 0.0f, 1e-6f);  // the least change that fits puts the negative channel at 0
  EXPECT_NEAR(luminance(in), luminance(out_of_gamut), 1e-6f);
  // Hue direction kept: the colour lies on the line from the grey to the original.
  const float Y = luminance(out_of_gamut);
  const float k = (in.b - Y) / (out_of_gamut.b - Y);
  EXPECT_NEAR(in.g - Y, k * (out_of_gamut.g - Y), 1e-6f);
  const Rgb fine{0.1f, 0.2f, 0.3f};
  EXPECT_EQ(desaturate_into_gamut(fine), fine);
}

}  // namespace
}  // namespace skyrender

#include "core/common/fast_angles.h"

namespace skyrender {
namespace {

TEST(FastAngles, WithinTheirStatedErrors) {
  for (double x = -1.0; x <= 1.0; x += 1e-4) EXPECT_NEAR(fast_acos(x), std::acos(x), 2e-7) << x;
  EXPECT_NEAR(fast_acos(1.0), 0.0, 1e-9);
  EXPECT_NEAR(fast_acos(-1.0), kPi, 1e-7);
  for (double a = -3.14159; a <= 3.14159; a += 1e-3)
    for (double r : {1e-3, 1.0, 7e3})
      EXPECT_NEAR(fast_abs_atan2(r * std::sin(a), r * std::cos(a)), std::abs(std::atan2(std::sin(a), std::cos(a))), 1e-5)
          << a;
  EXPECT_EQ(fast_abs_atan2(0.0, 0.0), 0.0);
  EXPECT_NEAR(fast_abs_atan2(0.0, -1.0), kPi, 1e-12);
}

}  // namespace
}  // namespace skyrender

#include "core/common/fast_exp.h"

namespace skyrender {
namespace {

TEST(FastExp, WithinItsStatedErrors) {
  for (double x = -1.0; x <= 1.0; x += 1e-4) {
    const double e = std::exp(static_cast<double>(static_cast<float>(x)));
    EXPECT_NEAR(fast_exp(static_cast<float>(x)), e, 3e-7 * e) << x;
  }
  for (double x = -87.0; x <= 87.0; x += 0.01) {
    const double e = std::exp(static_cast<double>(static_cast<float>(x)));
    EXPECT_NEAR(fast_exp(static_cast<float>(x)), e, 5e-7 * e) << x;  // the Cody-Waite reduction
  }
  EXPECT_EQ(fast_exp(0.0f), 1.0f);
  EXPECT_EQ(fast_exp(-100.0f), 0.0f);
  EXPECT_EQ(fast_exp(-INFINITY), 0.0f);
  EXPECT_EQ(fast_exp(NAN), 0.0f);
  EXPECT_TRUE(std::isfinite(fast_exp(1000.0f)));
}

}  // namespace
}  // namespace skyrender

namespace skyrender {
namespace {

// The shipped LUT's sky stays bounded up to the geometric horizon at every layer altitude and in
// between: away from the sun no clear sky is brighter than a few 10^4 cd/m^2. Before the gradation
// floor (thesis_model.cpp, layer_gradation_cosine) it reached 1.8e8 cd/m^2 at 12 km.
TEST(ThesisModel, ShippedSkyIsBoundedUpToTheGeometricHorizon) {
  const ThesisLut lut = read_lut(std::string(SKYRENDER_SOURCE_DIR) + "/configs/lut/default.lut");
  ThesisModel m(lut, with_turbidity(2.0), AltitudeInterpolation::kLogLuminance, "default.lut");
  std::vector<double> altitudes_m = lut.grid.layer_altitudes_m;  // every layer and every midpoint
  for (std::size_t i = 0; i + 1 < lut.grid.layer_altitudes_m.size(); ++i)
    altitudes_m.push_back(0.5 * (lut.grid.layer_altitudes_m[i] + lut.grid.layer_altitudes_m[i + 1]));
  for (double h : altitudes_m) {
    for (double sun_deg : {30.0, 60.0, 85.0}) {
      m.prepare({h, sun_deg * kDegToRad});
      const double horizon_deg = 90.0 + horizon_dip_rad(h) / kDegToRad;
      for (double zenith = 60.0; zenith <= horizon_deg; zenith += 0.25) {
        for (double azimuth = 60.0; azimuth <= 180.0; azimuth += 30.0) {
          const glm::dvec3 v(std::sin(zenith * kDegToRad) * std::cos(azimuth * kDegToRad), std::sin(zenith * kDegToRad) * std::sin(azimuth * kDegToRad),
                             std::cos(zenith * kDegToRad));
          EXPECT_LT(luminance(m.sky_radiance(v)), 5e4) << "h " << h << " sun " << sun_deg << " view " << zenith << "," << azimuth;
        }
      }
    }
  }
}

}  // namespace
}  // namespace skyrender
