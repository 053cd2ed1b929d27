// Speed of the reference solver. Run: build/bench/radiative_bench (add --benchmark_min_time=0.2
// for quicker, noisier figures). Times are wall clock on all cores TBB is given.
#include <cmath>
#include <memory>

#include <benchmark/benchmark.h>
#include <tbb/parallel_for.h>

#include "core/common/math_constants.h"
#include "core/radiative/multiple_scattering.h"
#include "core/sky/reference/reference_model.h"
#include "core/radiative/reference_solver.h"

namespace skyrender {
namespace {


const ReferenceSolver& solver() {
  static const std::unique_ptr<ReferenceSolver> s = [] {
    AtmosphereParameters p;
    p.turbidity = 3.0;
    return std::make_unique<ReferenceSolver>(Atmosphere(p), SolverSettings{});
  }();
  return *s;
}

// All precomputation for one turbidity (tables of columns, every order of scattering), no cache.
void BM_PrecomputeOneTurbidity(benchmark::State& state) {
  AtmosphereParameters p;
  p.turbidity = static_cast<double>(state.range(0));
  for (auto _ : state) {
    const ReferenceSolver s(Atmosphere(p), SolverSettings{});
    benchmark::DoNotOptimize(s.tables().sky_irradiance.data());
  }
  state.SetLabel("turbidity " + std::to_string(state.range(0)));
}
BENCHMARK(BM_PrecomputeOneTurbidity)->Arg(3)->Arg(10)->Unit(benchmark::kSecond)->Iterations(1);

// The thesis's 271-direction sky map (zenith + 9 rings x 30 azimuths), exact spectral answers,
// one TBB task per ring, at 6 km with the sun at 60 deg.
void BM_SkyMap271(benchmark::State& state) {
  const ReferenceSolver& s = solver();
  const double r = s.atmosphere().ground_radius_m() + static_cast<double>(state.range(0));
  const double ts = 60 * kDegToRad, mu_s = std::cos(ts);
  std::vector<Spectrum> out(271);
  for (auto _ : state) {
    tbb::parallel_for(0, 10, [&](int ring) {
      const double th = ring * 10 * kDegToRad;
      for (int k = 0; k < (ring == 0 ? 1 : 30); ++k) {
        const double ph = k * 12 * kDegToRad;
        const double nu = std::cos(th) * mu_s + std::sin(th) * std::sin(ts) * std::cos(ph);
        out[ring == 0 ? 0 : 1 + (ring - 1) * 30 + k] = s.sky_radiance(r, std::cos(th), mu_s, nu);
      }
    });
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel("altitude " + std::to_string(state.range(0)) + " m");
}
BENCHMARK(BM_SkyMap271)->Arg(0)->Arg(6000)->Arg(30000)->Unit(benchmark::kMillisecond);

// One exact spectral sky radiance / segment (a ray march), single thread.
void BM_ExactSkyRadiance(benchmark::State& state) {
  const ReferenceSolver& s = solver();
  const double r = s.atmosphere().ground_radius_m() + 2000.0;
  int i = 0;
  for (auto _ : state) {
    const double th = (i++ % 170) * kDegToRad;
    benchmark::DoNotOptimize(s.sky_radiance(r, std::cos(th), 0.5, 0.3));
  }
}
BENCHMARK(BM_ExactSkyRadiance)->Unit(benchmark::kMicrosecond);

// The whole view table of a new observer (every node; a frame computes only the nodes it reads:
// BM_FrameInMotion/reference of render_bench), solver already built.
void BM_ViewTableFill(benchmark::State& state) {
  ViewTable table(solver(), 1000.0, 40.0 * kDegToRad);
  double sun = 40.0;
  for (auto _ : state) {
    sun += 0.01;
    table.move_observer(1000.0, sun * kDegToRad);
    table.fill();
  }
}
BENCHMARK(BM_ViewTableFill)->Unit(benchmark::kMillisecond)->UseRealTime();

// Per-pixel reads after prepare(): sky radiance and a segment, single thread.
void BM_PixelSkyRadiance(benchmark::State& state) {
  static ReferenceModel m(AtmosphereParameters{}, ReferenceModelSettings{});
  m.prepare({1000.0, 40 * kDegToRad});
  m.view_table().fill();  // reads, not the nodes' first computation
  int i = 0;
  for (auto _ : state) {
    const double th = (i % 1000) * 0.00314, ph = (i / 1000 % 100) * 0.0628;
    ++i;
    benchmark::DoNotOptimize(m.sky_radiance({std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)}));
  }
}
BENCHMARK(BM_PixelSkyRadiance)->Unit(benchmark::kNanosecond);

void BM_PixelSegment(benchmark::State& state) {
  static ReferenceModel m(AtmosphereParameters{}, ReferenceModelSettings{});
  m.prepare({1000.0, 40 * kDegToRad});
  m.view_table().fill();
  int i = 0;
  for (auto _ : state) {
    const double th = 1.5 + (i % 1000) * 0.0005, ph = (i / 1000 % 100) * 0.0628;
    ++i;
    benchmark::DoNotOptimize(
        m.segment({std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)}, 100.0 + (i % 777) * 50.0));
  }
}
BENCHMARK(BM_PixelSegment)->Unit(benchmark::kNanosecond);

}  // namespace
}  // namespace skyrender
