// Cost of the thesis model's stages. Per-pixel calls (sky_radiance, segment) evaluate a fixed,
// deterministic set of 4096 view directions over the whole sphere (lengths 100 m .. 100 km for
// segment, as bench/models_bench.cpp), so that items/s compares with the other models' figures.
//   build-th/bench/thesis_bench --benchmark_min_time=0.2
// The LUT is the shipped configs/lut/default.lut; one cell's bake uses the synthetic source (exact
// Perez skies: the fit only) and, when built in, the reference solver (simulation + fit).
#include <cmath>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/common/atomic_file.h"
#include "core/common/math_constants.h"
#include "core/sky/none_model.h"
#include "core/bake/bake.h"
#include "core/sky/perez_lut/lut_file.h"
#include "core/bake/synthetic_sky_model.h"
#include "core/sky/perez_lut/thesis_model.h"
#include "core/bake/reference_sky_source.h"

namespace skyrender {
namespace {

constexpr int kCalls = 4096;
const std::string kLut = std::string(SKYRENDER_SOURCE_DIR) + "/configs/lut/default.lut";

std::vector<glm::dvec3> directions() {
  std::vector<glm::dvec3> v;  // a Fibonacci sphere
  const double golden = 2.39996322972865332;
  for (int i = 0; i < kCalls; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / kCalls;
    const double r = std::sqrt(1.0 - z * z);
    v.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
  }
  return v;
}

ThesisModel thesis_model(AltitudeInterpolation s = AltitudeInterpolation::kLogLuminance) {
  return ThesisModel(read_lut(kLut), AtmosphereParameters{}, s, kLut);
}

void BM_lut_load(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(read_lut(kLut));
}
BENCHMARK(BM_lut_load)->Unit(benchmark::kMicrosecond);

// prepare() with conditions that change every call (the sun moves by 0.01 deg), so every call
// rebuilds the sky texture. Arg: 0 = log-luminance (2 layers), 1 = lagrange (4 layers).
void BM_sky_map_rebuild(benchmark::State& state) {
  ThesisModel m = thesis_model(state.range(0) ? AltitudeInterpolation::kLagrange : AltitudeInterpolation::kLogLuminance);
  double sun = 40.0;
  for (auto _ : state) {
    sun = sun > 80.0 ? 40.0 : sun + 0.01;
    benchmark::DoNotOptimize(m.prepare({9000.0, sun * kDegToRad}));
  }
}
BENCHMARK(BM_sky_map_rebuild)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Arg: 0 = thesis, 1 = none (the floor).
std::unique_ptr<AtmosphereModel> per_pixel_model(int which) {
  if (which == 1) return make_none_model();
  return std::make_unique<ThesisModel>(read_lut(kLut), AtmosphereParameters{}, AltitudeInterpolation::kLogLuminance, kLut);
}

void BM_sky_radiance(benchmark::State& state) {
  auto m = per_pixel_model(static_cast<int>(state.range(0)));
  m->prepare({1000.0, 40.0 * kDegToRad});
  const auto dirs = directions();
  for (auto _ : state)
    for (const glm::dvec3& d : dirs) benchmark::DoNotOptimize(m->sky_radiance(d));
  state.SetItemsProcessed(state.iterations() * kCalls);
}
BENCHMARK(BM_sky_radiance)->Arg(0)->Arg(1);

void BM_segment(benchmark::State& state) {
  auto m = per_pixel_model(static_cast<int>(state.range(0)));
  m->prepare({1000.0, 40.0 * kDegToRad});
  const auto dirs = directions();
  std::vector<double> len;
  for (int i = 0; i < kCalls; ++i) len.push_back(100.0 * std::pow(1000.0, (i % 64) / 63.0));
  for (auto _ : state)
    for (int i = 0; i < kCalls; ++i) benchmark::DoNotOptimize(m->segment(dirs[i], len[i]));
  state.SetItemsProcessed(state.iterations() * kCalls);
}
BENCHMARK(BM_segment)->Arg(0)->Arg(1);

// The batch forms the renderer calls (ViewBatch of 256 lanes, FloatV), on the same directions and
// lengths as BM_sky_radiance / BM_segment; items/s is pixels per second.
std::vector<ViewBatch> batches() {
  const auto dirs = directions();
  std::vector<ViewBatch> out(kCalls / ViewBatch::kCapacity);
  for (int i = 0; i < kCalls; ++i)
    out[static_cast<std::size_t>(i / ViewBatch::kCapacity)].push(static_cast<float>(dirs[i].x), static_cast<float>(dirs[i].y),
                                                               static_cast<float>(dirs[i].z),
                                                               static_cast<float>(100.0 * std::pow(1000.0, (i % 64) / 63.0)));
  return out;
}

void BM_sky_radiance_batch(benchmark::State& state) {
  auto m = per_pixel_model(static_cast<int>(state.range(0)));
  m->prepare({1000.0, 40.0 * kDegToRad});
  const auto views = batches();
  RgbBatch out;
  for (auto _ : state)
    for (const ViewBatch& b : views) {
      m->sky_radiance_batch(b, out);
      benchmark::DoNotOptimize(out.r[0]);
    }
  state.SetItemsProcessed(state.iterations() * kCalls);
}
BENCHMARK(BM_sky_radiance_batch)->Arg(0)->Arg(1);

void BM_segment_batch(benchmark::State& state) {
  auto m = per_pixel_model(static_cast<int>(state.range(0)));
  m->prepare({1000.0, 40.0 * kDegToRad});
  const auto views = batches();
  RgbBatch t, l;
  for (auto _ : state)
    for (const ViewBatch& b : views) {
      m->segment_batch(b, t, l);
      benchmark::DoNotOptimize(l.r[0]);
    }
  state.SetItemsProcessed(state.iterations() * kCalls);
}
BENCHMARK(BM_segment_batch)->Arg(0)->Arg(1);

// One cell: simulate the 271-direction map and fit Y, x, y. Arg: 0 = synthetic, 1 = reference.
void BM_bake_one_cell(benchmark::State& state) {
  std::unique_ptr<AtmosphereModel> source;
  if (state.range(0) == 0) {
    source = make_synthetic_sky_model(0.0);
  } else {
    source = make_reference_sky_source(AtmosphereParameters{}, 3.0);  // tables: outside the timing
  }
  double sun = 30.0;
  for (auto _ : state) {
    sun = sun > 80.0 ? 30.0 : sun + 1.0;
    const SkyMap map = simulate_sky_map(*source, {6000.0, sun * kDegToRad}, DirectionSet::kThesis271,
                                        HorizonMapping::kRemappedZenith);
    benchmark::DoNotOptimize(fit_sky_map(map, nullptr, "bench"));
  }
}
BENCHMARK(BM_bake_one_cell)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace skyrender
