#pragma once
// The bake (thesis-model.md, "Pre-processing"): for every cell (reference layer, turbidity, sun
// zenith) simulate the sky map with a sky source, convert each direction to Yxy, fit the Perez
// function to Y, x and y (perez_fit.h) and store the coefficients, the zenith Yxy and the fit's
// error in a ThesisLut.
//
// Parallel over chains of cells: one chain is one turbidity (the reference solver precomputes its
// tables per atmosphere, so one source model serves a whole chain). Each fit also starts from its
// neighbour's solution, which keeps the coefficients smooth along the axis that is interpolated:
// a layer's first sun zenith from the layer below's, the others from the previous sun zenith of
// their layer (so, after the first column, a chain's layers are fitted in parallel). Every cell
// gets the same start whatever the thread that runs it, so the LUT's bytes do not depend on the
// thread count.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/sky/atmosphere_model.h"
#include "core/bake/bake_config.h"
#include "core/sky/perez_lut/lut.h"
#include "core/bake/perez_fit.h"

namespace skyrender {

// Where the simulated skies come from. `make(turbidity)` is called once per chain (from any
// thread); the models it returns must give the same sky for the same conditions, whatever came
// before.
struct SkySource {
  std::string name, version;
  std::function<std::unique_ptr<AtmosphereModel>(double turbidity)> make;
};

// The source a config asks for. Throws InputError when it names the reference solver and this
// build has none.
SkySource make_sky_source(const BakeConfig& config);

// The hash of every input of a bake: atmosphere, grid, direction set (every direction of every
// layer), horizon mapping, fit settings, source name and version.
std::uint64_t bake_input_hash(const BakeConfig& config, const SkySource& source);

// One simulated sky map in the form the fit takes.
struct SkyMap {
  std::vector<PerezSample> Y, x, y;  // one sample per direction, same order
  Yxy zenith;
  double zenith_gradation_cosine = 1.0;
  double sun_zenith_rad = 0.0;
};
SkyMap simulate_sky_map(AtmosphereModel& model, const SkyConditions& conditions, DirectionSet directions,
                        HorizonMapping mapping);

// Fits one map. `previous` (may be null) is the neighbouring cell's fit, tried as a start first.
// Throws RunError naming `cell_name` when a channel's fit does not converge.
LutCell fit_sky_map(const SkyMap& map, const LutCell* previous, const std::string& cell_name);

using BakeProgress = std::function<void(std::size_t cells_done, std::size_t cells_total)>;

// threads <= 0: all cores. progress (may be empty) is called after each cell, from worker threads,
// serialised by the bake.
ThesisLut bake_lut(const BakeConfig& config, const SkySource& source, int threads, const BakeProgress& progress = {});

// The --report CSV: one row per cell.
std::string bake_report_csv(const ThesisLut& lut);

// The LUT at `lut_path`, baked there first from the grid of `bake_config_path` for `atmosphere`
// when no file is there (a scene's model.lut.bake_if_missing). Returns true when it baked.
bool bake_lut_file_if_missing(const std::string& lut_path, const std::string& bake_config_path,
                              const AtmosphereParameters& atmosphere);

// "h=6000 m, T=3, sun zenith=45 deg": how errors name a cell.
std::string cell_name(double altitude_m, double turbidity, double sun_zenith_deg);

}  // namespace skyrender
