// Interpolation across the reference layers: exact at the layer altitudes, continuous between,
// and each scheme reproduces what it should exactly (cubics for Lagrange, exponentials in Y for
// log-luminance).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/sky/perez_lut/altitude_interpolation.h"

namespace skyrender {
namespace {

const std::vector<double> kLayers = {0.0, 6000.0, 12000.0, 20000.0, 30000.0};
const std::vector<Yxy> kValues = {{5000.0, 0.28, 0.29}, {3100.0, 0.27, 0.28}, {1900.0, 0.255, 0.265},
                                  {900.0, 0.24, 0.25}, {300.0, 0.23, 0.235}};

Yxy at(AltitudeInterpolation s, double h, const std::vector<Yxy>& v = kValues) {
  return interpolate_layers(s, altitude_weights(s, kLayers, h), v);
}

TEST(AltitudeInterpolation, ExactAtTheLayerAltitudes) {
  for (AltitudeInterpolation s : {AltitudeInterpolation::kLagrange, AltitudeInterpolation::kLogLuminance})
    for (std::size_t i = 0; i < kLayers.size(); ++i) {
      const Yxy v = at(s, kLayers[i]);
      EXPECT_EQ(v.Y, kValues[i].Y) << to_string(s) << " layer " << i;
      EXPECT_EQ(v.x, kValues[i].x);
      EXPECT_EQ(v.y, kValues[i].y);
    }
}

TEST(AltitudeInterpolation, ContinuousEverywhereIncludingWhereTheWindowMoves) {
  for (AltitudeInterpolation s : {AltitudeInterpolation::kLagrange, AltitudeInterpolation::kLogLuminance}) {
    for (double h : {0.0, 6000.0, 12000.0, 20000.0, 30000.0, 3000.0, 16000.0}) {
      const double eps = 1e-6;  // m
      const Yxy below = at(s, h - eps), above = at(s, h + eps);
      // The slope is at most ~1 cd m^-2 per metre here, so 1e-6 m moves Y by < 1e-5.
      EXPECT_NEAR(below.Y, above.Y, 1e-5) << to_string(s) << " h=" << h;
      EXPECT_NEAR(below.x, above.x, 1e-9) << to_string(s) << " h=" << h;
    }
  }
}

TEST(AltitudeInterpolation, LagrangeReproducesCubicsInsideEachWindow) {
  // Lagrange through 4 nodes is exact for polynomials of degree <= 3 (independent of the weights'
  // form): Y(h) = 1000 + 0.2 h - 1e-5 h^2 + 2e-10 h^3 on both windows.
  auto cubic = [](double h) { return 1000.0 + 0.2 * h - 1e-5 * h * h + 2e-10 * h * h * h; };
  std::vector<Yxy> v;
  for (double z : kLayers) v.push_back({cubic(z), 0.3, 0.3});
  for (double h : {1000.0, 9000.0, 15000.0, 25000.0})
    EXPECT_NEAR(at(AltitudeInterpolation::kLagrange, h, v).Y, cubic(h), 1e-9 * cubic(h)) << h;
}

TEST(AltitudeInterpolation, LogLuminanceReproducesExponentialLuminance) {
  // Y = Y0 exp(-h / 8 km) is what an exponential atmosphere's sky roughly does.
  std::vector<Yxy> v;
  for (double z : kLayers) v.push_back({4000.0 * std::exp(-z / 8000.0), 0.3, 0.3});
  for (double h : {1000.0, 9000.0, 15000.0, 25000.0})
    EXPECT_NEAR(at(AltitudeInterpolation::kLogLuminance, h, v).Y, 4000.0 * std::exp(-h / 8000.0), 1e-9 * 4000.0) << h;
}

TEST(AltitudeInterpolation, HoldsTheEndValuesOutsideTheLayers) {
  EXPECT_EQ(at(AltitudeInterpolation::kLagrange, -5.0).Y, kValues.front().Y);
  EXPECT_EQ(at(AltitudeInterpolation::kLogLuminance, 31000.0).Y, kValues.back().Y);
}

TEST(AltitudeInterpolation, LagrangeOvershootIsClampedToColours) {
  // A layer that is black: the cubic dips below 0 between layers 2 and 4.
  std::vector<Yxy> v = kValues;
  v[3].Y = 0.0;
  for (double h = 12000.0; h <= 30000.0; h += 500.0) {
    const Yxy c = at(AltitudeInterpolation::kLagrange, h, v);
    EXPECT_GE(c.Y, 0.0) << h;
    EXPECT_GT(c.x, 0.0);
    EXPECT_LT(c.x + c.y, 1.0);
  }
}

}  // namespace
}  // namespace skyrender
