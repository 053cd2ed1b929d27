#include "core/bake/bake.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/common/error.h"
#include "core/common/text.h"
#include "core/sky/perez_lut/lut_file.h"
#include "core/spectral/spectral_data.h"
#include "core/sky/perez_lut/atmosphere_hash.h"
#include "core/common/fnv1a.h"
#include "core/bake/synthetic_sky_model.h"
#include "core/bake/reference_sky_source.h"

namespace skyrender {
namespace {

constexpr double kDeg = kPi / 180.0;
// Bumped whenever the fit (bounds, starts, residuals, tolerances) changes what it computes.
constexpr const char* kFitVersion = "perez-fit/2 (s, b, C, D, E) lm dense-qr 14 starts 12+4 stall-1e-4";

Xyz sky_xyz(const AtmosphereModel& model, const glm::dvec3& v) {
  if (const std::optional<Spectrum> s = model.sky_spectrum(v)) return spectrum_to_xyz(*s);
  return to_xyz(model.sky_radiance(v));
}

}  // namespace

std::string cell_name(double altitude_m, double turbidity, double sun_zenith_deg) {
  return "h=" + format_number(altitude_m, 10) + " m, T=" + format_number(turbidity, 10) +
         ", sun zenith=" + format_number(sun_zenith_deg, 10) + " deg";
}

SkySource make_sky_source(const BakeConfig& config) {
  if (config.source == SkySourceKind::kSynthetic) {
    const double noise = config.synthetic_noise;
    return {"synthetic-perez", "1 noise=" + format_number(noise, 10), [noise](double turbidity) { return make_synthetic_sky_model(turbidity, noise); }};
  }
  const AtmosphereParameters atmosphere = config.atmosphere;
  return {"reference", reference_sky_source_version(),
          [atmosphere](double turbidity) { return make_reference_sky_source(atmosphere, turbidity); }};
}

std::uint64_t bake_input_hash(const BakeConfig& config, const SkySource& source) {
  Fnv1a64 h;
  h.str("thesis-lut-inputs/1");
  h.u64(atmosphere_hash(config.atmosphere));
  for (const auto* axis : {&config.grid.layer_altitudes_m, &config.grid.turbidities, &config.grid.sun_zeniths_deg}) {
    h.u64(axis->size());
    for (double v : *axis) h.f64(v);
  }
  h.str(to_string(config.directions)).str(to_string(config.horizon_mapping));
  for (double alt : config.grid.layer_altitudes_m)
    for (const SkyDirection& d : make_sky_directions(config.directions, alt)) h.f64(d.zenith_rad).f64(d.azimuth_rad);
  h.str(kFitVersion);
  for (double b : kPerezLowerBounds) h.f64(b);
  for (double b : kPerezUpperBounds) h.f64(b);
  h.str(source.name).str(source.version);
  return h.value();
}

SkyMap simulate_sky_map(AtmosphereModel& model, const SkyConditions& conditions, DirectionSet directions,
                        HorizonMapping mapping) {
  model.prepare(conditions);
  const double dip = horizon_dip_rad(conditions.observer_altitude_m);
  SkyMap map;
  map.sun_zenith_rad = conditions.sun_zenith_rad;
  map.zenith_gradation_cosine = gradation_cosine(mapping, 0.0, dip);
  map.zenith = to_Yxy(sky_xyz(model, {0.0, 0.0, 1.0}));
  for (const SkyDirection& d : make_sky_directions(directions, conditions.observer_altitude_m)) {
    const glm::dvec3 v = to_sun_frame(d);
    const Yxy c = to_Yxy(sky_xyz(model, v));
    const double g = gradation_cosine(mapping, d.zenith_rad, dip);
    const double gamma = angle_to_sun_rad(v, conditions.sun_zenith_rad);
    map.Y.push_back({g, gamma, c.Y});
    map.x.push_back({g, gamma, c.x});
    map.y.push_back({g, gamma, c.y});
  }
  return map;
}

LutCell fit_sky_map(const SkyMap& map, const LutCell* previous, const std::string& name) {
  if (!(map.zenith.Y > 0.0) || !std::isfinite(map.zenith.Y))
    throw RunError("cell " + name + ": the simulated zenith luminance is not positive");
  LutCell cell;
  cell.zenith_Y_cd_m2 = map.zenith.Y;
  cell.zenith_x = map.zenith.x;
  cell.zenith_y = map.zenith.y;
  const double zenith_values[3] = {map.zenith.Y, map.zenith.x, map.zenith.y};
  const std::vector<PerezSample>* samples[3] = {&map.Y, &map.x, &map.y};
  const char* channel_names[3] = {"Y", "x", "y"};
  cell.fit.converged = true;
  for (int ch = 0; ch < 3; ++ch) {
    const PerezResidual kind = ch == kChannelY ? PerezResidual::kRelative : PerezResidual::kAbsolute;
    std::vector<PerezCoefficients> starts;
    if (previous) starts.push_back(previous->perez[ch]);
    for (const PerezCoefficients& s : default_perez_starts(kind)) starts.push_back(s);
    const PerezFitProblem problem{*samples[ch], zenith_values[ch], map.zenith_gradation_cosine, map.sun_zenith_rad, kind};
    const PerezFit fit = fit_perez(problem, starts);
    if (!fit.converged)
      throw RunError("cell " + name + ": the Perez fit of " + channel_names[ch] + " did not converge (" +
                     fit.message + ")");
    cell.perez[ch] = fit.coefficients;
    cell.fit.iterations[ch] = static_cast<std::uint32_t>(fit.iterations);
  }
  // The fit's error over the map's directions.
  double sum_sq = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < map.Y.size(); ++i) {
    const auto value = [&](int ch, const PerezSample& s) {
      return perez_value(cell.perez[ch], zenith_values[ch], s.gradation_cosine, s.gamma_rad, map.zenith_gradation_cosine,
                         map.sun_zenith_rad);
    };
    if (map.Y[i].value > 0.0) {
      const double rel = (value(kChannelY, map.Y[i]) - map.Y[i].value) / map.Y[i].value;
      sum_sq += rel * rel;
      ++n;
      cell.fit.max_rel_Y = std::max(cell.fit.max_rel_Y, std::abs(rel));
    }
    cell.fit.max_abs_dx = std::max(cell.fit.max_abs_dx, std::abs(value(kChannelX, map.x[i]) - map.x[i].value));
    cell.fit.max_abs_dy = std::max(cell.fit.max_abs_dy, std::abs(value(kChannelSmallY, map.y[i]) - map.y[i].value));
  }
  cell.fit.rms_rel_Y = n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0;
  return cell;
}

ThesisLut bake_lut(const BakeConfig& config, const SkySource& source, int threads, const BakeProgress& progress) {
  const LutGrid& g = config.grid;
  ThesisLut lut;
  lut.grid = g;
  lut.horizon_mapping = config.horizon_mapping;
  lut.direction_set = config.directions;
  lut.direction_count = static_cast<std::uint32_t>(make_sky_directions(config.directions, 0.0).size());
  lut.atmosphere_hash = atmosphere_hash(config.atmosphere);
  lut.input_hash = bake_input_hash(config, source);
  lut.solver_name = source.name;
  lut.solver_version = source.version;
  lut.cells.resize(g.cell_count());

  const std::size_t chains = g.turbidities.size();
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  const std::size_t layers = g.layer_altitudes_m.size(), suns = g.sun_zeniths_deg.size();
  auto run_chain = [&](std::size_t t) {
    std::unique_ptr<AtmosphereModel> model = source.make(g.turbidities[t]);
    // Every map of the chain first, on this thread: a model is prepared for one set of conditions
    // at a time, and the maps are a small part of a chain (~0.3 s of CPU against ~3 s for its fits).
    std::vector<SkyMap> maps(layers * suns);
    for (std::size_t layer = 0; layer < layers; ++layer)
      for (std::size_t s = 0; s < suns; ++s)
        maps[layer * suns + s] = simulate_sky_map(*model, {g.layer_altitudes_m[layer], g.sun_zeniths_deg[s] * kDeg},
                                                  config.directions, config.horizon_mapping);
    model.reset();  // the solver's tables are no longer needed
    auto fit_cell = [&](std::size_t layer, std::size_t s, const LutCell* previous) {
      LutCell& cell = lut.cells[lut.index(layer, t, s)];
      cell = fit_sky_map(maps[layer * suns + s], previous, cell_name(g.layer_altitudes_m[layer], g.turbidities[t], g.sun_zeniths_deg[s]));
      const std::size_t n = ++done;
      if (progress) {
        std::lock_guard lock(progress_mutex);
        progress(n, g.cell_count());
      }
    };
    // Each fit starts from its neighbour's solution: the first sun zenith of a layer from the layer
    // below's, the others from the previous sun zenith of their layer. So the first column is a
    // chain through the layers, and then each layer's row is a chain of its own: the rows are fitted
    // in parallel (a chain's fits would otherwise run on one core, and the last chain's leave the
    // other idle). Every fit gets the start it had in a walk layer by layer: the same cells.
    for (std::size_t layer = 0; layer < layers; ++layer)
      fit_cell(layer, 0, layer > 0 ? &lut.cells[lut.index(layer - 1, t, 0)] : nullptr);
    tbb::parallel_for(std::size_t{0}, layers, [&](std::size_t layer) {
      for (std::size_t s = 1; s < suns; ++s) fit_cell(layer, s, &lut.cells[lut.index(layer, t, s - 1)]);
    });
  };
  const int concurrency = threads > 0 ? threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(concurrency);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, chains, [&](std::size_t chain) { run_chain(chain); });
  });
  return lut;
}

std::string bake_report_csv(const ThesisLut& lut) {
  std::string out =
      "layer_altitude_m,turbidity,sun_zenith_deg,rms_rel_Y,max_rel_Y,max_abs_dx,max_abs_dy,iterations_Y,iterations_x,"
      "iterations_y,converged\n";
  const LutGrid& g = lut.grid;
  for (std::size_t l = 0; l < g.layer_altitudes_m.size(); ++l)
    for (std::size_t t = 0; t < g.turbidities.size(); ++t)
      for (std::size_t s = 0; s < g.sun_zeniths_deg.size(); ++s) {
        const FitStatistics& f = lut.cell(l, t, s).fit;
        char row[400];
        std::snprintf(row, sizeof row, "%.10g,%.10g,%.10g,%.6g,%.6g,%.6g,%.6g,%u,%u,%u,%d\n", g.layer_altitudes_m[l],
                      g.turbidities[t], g.sun_zeniths_deg[s], f.rms_rel_Y, f.max_rel_Y, f.max_abs_dx, f.max_abs_dy,
                      f.iterations[0], f.iterations[1], f.iterations[2], f.converged ? 1 : 0);
        out += row;
      }
  return out;
}

bool bake_lut_file_if_missing(const std::string& lut_path, const std::string& bake_config_path,
                              const AtmosphereParameters& atmosphere) {
  if (std::filesystem::exists(lut_path)) return false;
  if (bake_config_path.empty()) throw InputError(lut_path + ": no LUT there, and no bake config given to bake one");
  BakeConfig config = load_bake_config(bake_config_path);
  config.atmosphere = atmosphere;
  write_lut(lut_path, bake_lut(config, make_sky_source(config), 0));
  return true;
}

}  // namespace skyrender
