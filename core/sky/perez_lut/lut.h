#pragma once
// The thesis model's look-up table: per cell (reference layer, turbidity, sun zenith) the Perez
// coefficients of Y, x and y, the simulated zenith Yxy and how well the fit matched the
// simulation. The file format is in lut_file.h; the bake that fills it in bake.h.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/spectral/color.h"
#include "core/sky/perez_lut/perez.h"
#include "core/sky/perez_lut/sky_directions.h"

namespace skyrender {

// The three axes of the table, each strictly increasing.
struct LutGrid {
  std::vector<double> layer_altitudes_m;  // the reference layers (thesis: 0, 6, 12, 20, 30 km)
  std::vector<double> turbidities;        // docs/spec/reference-atmosphere.md's T
  std::vector<double> sun_zeniths_deg;    // at the observer
  std::size_t cell_count() const { return layer_altitudes_m.size() * turbidities.size() * sun_zeniths_deg.size(); }
  bool operator==(const LutGrid&) const = default;
};

enum PerezChannel : int { kChannelY = 0, kChannelX = 1, kChannelSmallY = 2 };

// How well one cell's fit reproduces its simulated sky map, over the fitted directions.
struct FitStatistics {
  double rms_rel_Y = 0.0;   // RMS of (Y_fit - Y) / Y
  double max_rel_Y = 0.0;   // max |Y_fit - Y| / Y
  double max_abs_dx = 0.0;  // max |x_fit - x|
  double max_abs_dy = 0.0;  // max |y_fit - y|
  std::array<std::uint32_t, 3> iterations{};  // Ceres iterations, Y, x, y
  bool converged = false;                     // all three fits converged
  bool operator==(const FitStatistics&) const = default;
};

struct LutCell {
  std::array<PerezCoefficients, 3> perez;  // indexed by PerezChannel
  double zenith_Y_cd_m2 = 0.0;
  double zenith_x = 0.0, zenith_y = 0.0;
  FitStatistics fit;
  bool operator==(const LutCell&) const = default;
};

struct ThesisLut {
  LutGrid grid;
  HorizonMapping horizon_mapping = HorizonMapping::kRemappedZenith;
  DirectionSet direction_set = DirectionSet::kThesis271;
  std::uint32_t direction_count = 0;  // per map
  std::uint64_t atmosphere_hash = 0;  // atmosphere_hash() of the parameters the sky was simulated for
  std::uint64_t input_hash = 0;       // of every input of the bake (bake.h)
  std::string solver_name, solver_version;
  std::vector<LutCell> cells;         // [layer][turbidity][sun zenith], sun zenith fastest

  std::size_t index(std::size_t layer, std::size_t turbidity, std::size_t sun) const {
    return (layer * grid.turbidities.size() + turbidity) * grid.sun_zeniths_deg.size() + sun;
  }
  const LutCell& cell(std::size_t layer, std::size_t turbidity, std::size_t sun) const {
    return cells[index(layer, turbidity, sun)];
  }
  bool operator==(const ThesisLut&) const = default;
};

}  // namespace skyrender
