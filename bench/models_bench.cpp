// Per-call cost of sky_radiance() and segment() of every analytic model, the two calls made for
// every pixel of every frame. Each iteration evaluates a fixed, deterministic set of 4096 view
// directions (the whole sphere, so above and below the horizon) and, for segment(), lengths from
// 100 m to 100 km; items/s is calls per second. The same through the batch forms
// (sky_radiance_batch, segment_batch), and prepare() once per condition change.
//   build-bl/bench/models_bench --benchmark_min_time=0.2
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/common/math_constants.h"
#include "core/sky/analytic/hoffman_preetham_model.h"
#include "core/sky/analytic/nielsen_model.h"
#include "core/sky/none_model.h"
#include "core/sky/analytic/preetham_model.h"

namespace skyrender {
namespace {

constexpr int kCalls = 4096;

std::vector<glm::dvec3> directions() {
  // A Fibonacci sphere: evenly spread, deterministic.
  std::vector<glm::dvec3> v;
  const double golden = 2.39996322972865332;
  for (int i = 0; i < kCalls; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / kCalls;
    const double r = std::sqrt(1.0 - z * z);
    v.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
  }
  return v;
}

std::vector<double> lengths_m() {
  std::vector<double> d;
  for (int i = 0; i < kCalls; ++i) d.push_back(100.0 * std::pow(1000.0, (i % 64) / 63.0));  // 100 m .. 100 km
  return d;
}

std::unique_ptr<AtmosphereModel> make(int which) {
  const AtmosphereParameters p;
  switch (which) {
    case 0: return make_none_model();
    case 1: return make_hoffman_preetham_model(p);
    case 2: return make_preetham_model(p);
    default: return make_nielsen_model(p);
  }
}

SkyConditions frame_conditions() {
  SkyConditions c;
  c.observer_altitude_m = 1000.0;
  c.sun_zenith_rad = 40.0 * kPi / 180.0;
  return c;
}

void BM_sky_radiance(benchmark::State& state) {
  auto model = make(static_cast<int>(state.range(0)));
  model->prepare(frame_conditions());
  const auto dirs = directions();
  for (auto _ : state)
    for (const auto& v : dirs) benchmark::DoNotOptimize(model->sky_radiance(v));
  state.SetItemsProcessed(state.iterations() * kCalls);
  state.SetLabel(std::string(model->name()));
}

void BM_segment(benchmark::State& state) {
  auto model = make(static_cast<int>(state.range(0)));
  model->prepare(frame_conditions());
  const auto dirs = directions();
  const auto d = lengths_m();
  for (auto _ : state)
    for (int i = 0; i < kCalls; ++i) benchmark::DoNotOptimize(model->segment(dirs[i], d[i]));
  state.SetItemsProcessed(state.iterations() * kCalls);
  state.SetLabel(std::string(model->name()));
}

void BM_prepare(benchmark::State& state) {
  auto model = make(static_cast<int>(state.range(0)));
  SkyConditions c = frame_conditions();
  for (auto _ : state) {
    c.observer_altitude_m += 1.0;  // a new frame of a climbing flight: always a rebuild
    benchmark::DoNotOptimize(model->prepare(c));
  }
  state.SetLabel(std::string(model->name()));
}

// The batch forms (what the renderer calls: a 16x16 tile's pixels at a time, float, four lanes),
// on the same directions and lengths in batches of ViewBatch::kCapacity; items/s is pixels per second.
std::vector<ViewBatch> batches() {
  const auto dirs = directions();
  const auto d = lengths_m();
  std::vector<ViewBatch> out(kCalls / ViewBatch::kCapacity);
  for (int i = 0; i < kCalls; ++i) {
    ViewBatch& b = out[static_cast<std::size_t>(i / ViewBatch::kCapacity)];
    b.push(static_cast<float>(dirs[i].x), static_cast<float>(dirs[i].y), static_cast<float>(dirs[i].z), static_cast<float>(d[i]));
  }
  return out;
}

void BM_sky_radiance_batch(benchmark::State& state) {
  auto model = make(static_cast<int>(state.range(0)));
  model->prepare(frame_conditions());
  const auto views = batches();
  RgbBatch out;
  for (auto _ : state)
    for (const ViewBatch& b : views) {
      model->sky_radiance_batch(b, out);
      benchmark::DoNotOptimize(out.r[0]);
    }
  state.SetItemsProcessed(state.iterations() * kCalls);
  state.SetLabel(std::string(model->name()));
}

void BM_segment_batch(benchmark::State& state) {
  auto model = make(static_cast<int>(state.range(0)));
  model->prepare(frame_conditions());
  const auto views = batches();
  RgbBatch t, s;
  for (auto _ : state)
    for (const ViewBatch& b : views) {
      model->segment_batch(b, t, s);
      benchmark::DoNotOptimize(s.r[0]);
    }
  state.SetItemsProcessed(state.iterations() * kCalls);
  state.SetLabel(std::string(model->name()));
}

// 0 none, 1 hoffman-preetham, 2 preetham, 3 nielsen.
BENCHMARK(BM_sky_radiance)->DenseRange(0, 3);
BENCHMARK(BM_segment)->DenseRange(0, 3);
BENCHMARK(BM_sky_radiance_batch)->DenseRange(0, 3);
BENCHMARK(BM_segment_batch)->DenseRange(0, 3);
BENCHMARK(BM_prepare)->DenseRange(0, 3);

}  // namespace
}  // namespace skyrender
