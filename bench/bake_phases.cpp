// Where one chain of the default bake spends its CPU: the sky source's precomputation (all threads),
// then, on this thread only, the 95 sky maps and the 95 cells' Perez fits of that turbidity.
//   build/bench/bake_phases [turbidity ...]      (default: 3 10)
// CPU times: the process's (precomputation) and this thread's (maps, fits), seconds.
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <vector>

#include "core/bake/bake.h"
#include "core/bake/bake_config.h"
#include "core/bake/reference_sky_source.h"
#include "core/common/math_constants.h"

namespace {

double cpu_s(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace skyrender;
  std::vector<double> turbidities;
  for (int i = 1; i < argc; ++i) turbidities.push_back(std::atof(argv[i]));
  if (turbidities.empty()) turbidities = {3.0, 10.0};
  const BakeConfig config = parse_bake_config(std::string(default_bake_config_yaml()), kDefaultBakeConfigName);
  const LutGrid& g = config.grid;
  for (double T : turbidities) {
    const double p0 = cpu_s(CLOCK_PROCESS_CPUTIME_ID), w0 = cpu_s(CLOCK_MONOTONIC);
    std::unique_ptr<AtmosphereModel> model = make_reference_sky_source(config.atmosphere, T);
    const double p1 = cpu_s(CLOCK_PROCESS_CPUTIME_ID), w1 = cpu_s(CLOCK_MONOTONIC);
    double map_s = 0.0, fit_s = 0.0;
    std::vector<LutCell> cells;
    cells.reserve(g.layer_altitudes_m.size() * g.sun_zeniths_deg.size());
    for (std::size_t layer = 0; layer < g.layer_altitudes_m.size(); ++layer) {
      const LutCell* previous = layer > 0 ? &cells[(layer - 1) * g.sun_zeniths_deg.size()] : nullptr;
      for (double sun_deg : g.sun_zeniths_deg) {
        const double t0 = cpu_s(CLOCK_THREAD_CPUTIME_ID);
        const SkyMap map = simulate_sky_map(*model, {g.layer_altitudes_m[layer], sun_deg * kDegToRad}, config.directions,
                                            config.horizon_mapping);
        const double t1 = cpu_s(CLOCK_THREAD_CPUTIME_ID);
        cells.push_back(fit_sky_map(map, previous, "bench"));
        previous = &cells.back();
        map_s += t1 - t0;
        fit_s += cpu_s(CLOCK_THREAD_CPUTIME_ID) - t1;
      }
    }
    std::printf("T=%g: precompute %.2f s CPU (%.2f s wall), %zu maps %.2f s CPU, fits %.2f s CPU\n", T, p1 - p0,
                w1 - w0, cells.size(), map_s, fit_s);
  }
  return 0;
}
