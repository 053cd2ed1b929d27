#pragma once
// Interpolation of the reference layers' skies to the observer's altitude (thesis-model.md,
// "Run time" 1).
//
// kLagrange is the thesis's: 4-point Lagrange interpolation of Y, x and y over the layers. With
// five layers the four are chosen so that the window changes only at a layer altitude (layers
// 0..3 below layer 2, layers 1..4 above), which keeps the result continuous; the thesis does not
// say which four it uses. Lagrange on the non-uniform grid 0, 6, 12, 20, 30 km overshoots, so the
// result is clamped to Y >= 0 and to valid chromaticities.
// kLogLuminance interpolates ln Y and x, y linearly between the two neighbouring layers: the
// natural reading of the thesis's "exponential" interpolation.
// Both return each layer's value exactly at its altitude; below the lowest and above the highest
// layer the end values are held.
#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "core/spectral/color.h"

namespace skyrender {

enum class AltitudeInterpolation { kLagrange, kLogLuminance };
std::string_view to_string(AltitudeInterpolation s);

// Weights of each layer for an observer at altitude_m; at most 4 are non-zero and `first`,
// `count` say which (weights[first .. first + count)).
struct LayerWeights {
  std::vector<double> w;
  std::size_t first = 0, count = 0;
};
LayerWeights altitude_weights(AltitudeInterpolation scheme, std::span<const double> layer_altitudes_m,
                              double altitude_m);

// The interpolated colour from the layers' values at one direction (values[i] of layer i).
Yxy interpolate_layers(AltitudeInterpolation scheme, const LayerWeights& weights, std::span<const Yxy> values);

}  // namespace skyrender
