// Benchmarks of the ray-casting layer (docs/raytrace.md has the figures and the command).
//
// BM_BuildScene            device + buffers + BVH of the default terrain (1025^2 samples)
// BM_RayGeneration         the camera's rays alone: a fixed-work canary for machine noise
// BM_RawIntersect1         Embree rtcIntersect1, one ray at a time, default context
// BM_RawIntersect16        Embree rtcIntersect16 on 4x4 pixel packets, COHERENT context
// BM_TerrainTracer         TerrainTracer::intersect on the same packets (what the renderer uses)
// BM_TerrainTracerThreads  the same over tbb::parallel_for (all threads of the machine)
// BM_TerrainTracerShadows  TerrainTracer::occluded: shadow rays from the terrain hits of each
//                          block towards a sun 6 deg high in the south-west (partial batches)
// BM_SceneMemory4096       scene memory of a 4096^2 heightfield; only with --with-4096 (heavy:
//                          several GB and ~20 s for the triangle mesh)
// Each comes for both geometry kinds (/0 triangles, /1 grid). The ray benchmarks trace the
// primary rays of a 1280x720 pinhole camera (60 deg horizontal field of view) 1 km above the
// terrain centre, looking north 2 deg below the horizontal, and report Mrays/s and the hit fraction.
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "core/common/earth.h"
#include "raytrace/embree_scene.h"
#include "core/terrain/heightfield.h"
#include "raytrace/terrain_tracer.h"

namespace skyrender {
namespace {

constexpr int kWidth = 1280, kHeight = 720, kTile = 4;
constexpr double kHorizontalFov_deg = 60.0, kPitch_deg = -2.0, kCameraAboveGround_m = 1000.0;
constexpr double kDegToRad = kPi / 180.0;

const Heightfield& default_terrain() {
  static const Heightfield terrain = make_fbm_heightfield(FbmSettings{});
  return terrain;
}

TerrainGeometryKind kind_of(const benchmark::State& state) {
  return state.range(0) == 0 ? TerrainGeometryKind::kTriangles : TerrainGeometryKind::kGrid;
}

// The scenes and tracers are built once per kind and shared by the ray benchmarks.
const EmbreeScene& shared_scene(TerrainGeometryKind kind) {
  static std::map<TerrainGeometryKind, std::unique_ptr<EmbreeScene>> scenes;
  auto& s = scenes[kind];
  if (!s) s = std::make_unique<EmbreeScene>(default_terrain(), kind);
  return *s;
}

const TerrainTracer& shared_tracer(TerrainGeometryKind kind) {
  static std::map<TerrainGeometryKind, std::unique_ptr<TerrainTracer>> tracers;
  auto& t = tracers[kind];
  if (!t) t = TerrainTracer::create(default_terrain(), kind);
  return *t;
}

// The camera's primary rays in 4x4 pixel blocks, row-major over the blocks.
std::vector<RayBatch> camera_rays() {
  const Heightfield& hf = default_terrain();
  const glm::dvec3 eye(0.0, 0.0, hf.height_at(0.0, 0.0) + kCameraAboveGround_m);  // +z is up here
  const double pitch = kPitch_deg * kDegToRad;
  const glm::dvec3 forward(0.0, std::cos(pitch), std::sin(pitch)), right(1.0, 0.0, 0.0);
  const glm::dvec3 up = glm::cross(right, forward);
  const double half_w = std::tan(0.5 * kHorizontalFov_deg * kDegToRad), half_h = half_w * kHeight / kWidth;
  std::vector<RayBatch> batches;
  batches.reserve((kWidth / kTile) * (kHeight / kTile));
  for (int ty = 0; ty < kHeight; ty += kTile)
    for (int tx = 0; tx < kWidth; tx += kTile) {
      RayBatch b;
      b.count = RayBatch::kSize;
      for (int k = 0; k < RayBatch::kSize; ++k) {
        const int px = tx + k % kTile, py = ty + k / kTile;
        const double sx = (2.0 * (px + 0.5) / kWidth - 1.0) * half_w, sy = (1.0 - 2.0 * (py + 0.5) / kHeight) * half_h;
        const glm::dvec3 d = glm::normalize(forward + sx * right + sy * up);
        b.org_x[k] = float(eye.x); b.org_y[k] = float(eye.y); b.org_z[k] = float(eye.z);
        b.dir_x[k] = float(d.x); b.dir_y[k] = float(d.y); b.dir_z[k] = float(d.z);
        b.tnear[k] = 0.0f;
        b.tfar[k] = INFINITY;
      }
      batches.push_back(b);
    }
  return batches;
}

const std::vector<RayBatch>& shared_rays() {
  static const std::vector<RayBatch> rays = camera_rays();
  return rays;
}

void report_rays(benchmark::State& state, double hits) {
  const double rays = double(kWidth) * kHeight;
  state.counters["Mrays"] = benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["hit_fraction"] = hits / (rays * double(state.iterations()));
}

void BM_BuildScene(benchmark::State& state) {
  const Heightfield& hf = default_terrain();
  TerrainTracerStats stats;
  for (auto _ : state) {
    EmbreeScene scene(hf, kind_of(state));
    stats = scene.stats();
    benchmark::DoNotOptimize(scene.scene());
  }
  state.counters["bvh_build_ms"] = stats.build_ms;
  state.counters["setup_ms"] = stats.setup_ms;
  state.counters["memory_MB"] = double(stats.memory_bytes) * 1e-6;
  state.counters["primitives"] = double(stats.primitives);
}

void BM_RayGeneration(benchmark::State& state) {
  for (auto _ : state) {
    std::vector<RayBatch> rays = camera_rays();
    benchmark::DoNotOptimize(rays.data());
  }
  report_rays(state, 0.0);
}

void BM_RawIntersect1(benchmark::State& state) {
  const RTCScene scene = shared_scene(kind_of(state)).scene();
  const std::vector<RayBatch>& rays = shared_rays();
  double hits = 0;
  for (auto _ : state) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (const RayBatch& b : rays)
      for (int k = 0; k < b.count; ++k) {
        RTCRayHit rh;
        rh.ray.org_x = b.org_x[k]; rh.ray.org_y = b.org_y[k]; rh.ray.org_z = b.org_z[k];
        rh.ray.dir_x = b.dir_x[k]; rh.ray.dir_y = b.dir_y[k]; rh.ray.dir_z = b.dir_z[k];
        rh.ray.tnear = b.tnear[k]; rh.ray.tfar = b.tfar[k];
        rh.ray.time = 0.0f; rh.ray.mask = ~0u; rh.ray.id = 0; rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &context, &rh);
        hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
  }
  report_rays(state, hits);
}

void BM_RawIntersect16(benchmark::State& state) {
  const RTCScene scene = shared_scene(kind_of(state)).scene();
  const std::vector<RayBatch>& rays = shared_rays();
  alignas(64) int valid[16];
  for (int& v : valid) v = -1;  // every block is full: 1280 and 720 are multiples of 4
  double hits = 0;
  for (auto _ : state) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (const RayBatch& b : rays) {
      alignas(64) RTCRayHit16 rh;
      std::memcpy(rh.ray.org_x, b.org_x, sizeof b.org_x);
      std::memcpy(rh.ray.org_y, b.org_y, sizeof b.org_y);
      std::memcpy(rh.ray.org_z, b.org_z, sizeof b.org_z);
      std::memcpy(rh.ray.dir_x, b.dir_x, sizeof b.dir_x);
      std::memcpy(rh.ray.dir_y, b.dir_y, sizeof b.dir_y);
      std::memcpy(rh.ray.dir_z, b.dir_z, sizeof b.dir_z);
      std::memcpy(rh.ray.tnear, b.tnear, sizeof b.tnear);
      std::memcpy(rh.ray.tfar, b.tfar, sizeof b.tfar);
      for (int k = 0; k < 16; ++k) {
        rh.ray.time[k] = 0.0f; rh.ray.mask[k] = ~0u; rh.ray.id[k] = unsigned(k); rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, scene, &context, &rh);
      for (int k = 0; k < 16; ++k) hits += rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
    }
  }
  report_rays(state, hits);
}

void BM_TerrainTracer(benchmark::State& state) {
  const TerrainTracer& tracer = shared_tracer(kind_of(state));
  const std::vector<RayBatch>& rays = shared_rays();
  double hits = 0;
  for (auto _ : state) {
    for (const RayBatch& b : rays) {
      HitBatch h;
      tracer.intersect(b, h);
      for (int k = 0; k < 16; ++k) hits += h.hit[k];
    }
  }
  report_rays(state, hits);
}

void BM_TerrainTracerThreads(benchmark::State& state) {
  const TerrainTracer& tracer = shared_tracer(kind_of(state));
  const std::vector<RayBatch>& rays = shared_rays();
  double hits = 0;
  for (auto _ : state) {
    hits += tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, rays.size(), 64), 0.0,
        [&](const tbb::blocked_range<std::size_t>& r, double n) {
          for (std::size_t i = r.begin(); i != r.end(); ++i) {
            HitBatch h;
            tracer.intersect(rays[i], h);
            for (int k = 0; k < 16; ++k) n += h.hit[k];
          }
          return n;
        },
        [](double a, double b) { return a + b; });
  }
  report_rays(state, hits);
}

// Shadow rays of the camera's terrain hits, one batch per 4x4 block (only its hits: partial
// batches), starting half a metre above the hit like the renderer's.
std::vector<RayBatch> shadow_rays(const TerrainTracer& tracer) {
  const double elevation = 6.0 * kDegToRad, azimuth = 225.0 * kDegToRad;  // from east, CCW
  const glm::dvec3 sun(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  std::vector<RayBatch> batches;
  for (const RayBatch& b : shared_rays()) {
    HitBatch h;
    tracer.intersect(b, h);
    RayBatch s;
    s.count = 0;
    for (int k = 0; k < b.count; ++k) {
      if (!h.hit[k]) continue;
      const glm::dvec3 hit = glm::dvec3(b.org_x[k], b.org_y[k], b.org_z[k]) + double(h.t[k]) * glm::dvec3(b.dir_x[k], b.dir_y[k], b.dir_z[k]);
      const glm::dvec3 o = hit + 0.5 * earth::up(hit);
      const int i = s.count++;
      s.org_x[i] = float(o.x); s.org_y[i] = float(o.y); s.org_z[i] = float(o.z);
      s.dir_x[i] = float(sun.x); s.dir_y[i] = float(sun.y); s.dir_z[i] = float(sun.z);
      s.tnear[i] = 0.0f;
      s.tfar[i] = INFINITY;
    }
    if (s.count > 0) batches.push_back(s);
  }
  return batches;
}

void BM_TerrainTracerShadows(benchmark::State& state) {
  const TerrainTracer& tracer = shared_tracer(kind_of(state));
  const std::vector<RayBatch> batches = shadow_rays(tracer);
  double rays = 0, shadowed = 0;
  for (const RayBatch& b : batches) rays += b.count;
  for (auto _ : state) {
    for (const RayBatch& b : batches) {
      bool occluded[RayBatch::kSize];
      tracer.occluded(b, occluded);
      for (int k = 0; k < b.count; ++k) shadowed += occluded[k];
    }
  }
  state.counters["Mrays"] = benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["shadowed_fraction"] = shadowed / (rays * double(state.iterations()));
  state.counters["rays_per_batch"] = rays / double(batches.size());
}

void BM_SceneMemory4096(benchmark::State& state) {
  static const Heightfield terrain = [] {
    FbmSettings s;
    s.samples = 4096;
    return make_fbm_heightfield(s);
  }();
  TerrainTracerStats stats;
  for (auto _ : state) {
    EmbreeScene scene(terrain, kind_of(state));
    stats = scene.stats();
  }
  state.counters["memory_MB"] = double(stats.memory_bytes) * 1e-6;
  state.counters["peak_MB"] = double(stats.peak_memory_bytes) * 1e-6;
  state.counters["bvh_build_ms"] = stats.build_ms;
  state.counters["primitives"] = double(stats.primitives);
}

BENCHMARK(BM_BuildScene)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_RayGeneration)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RawIntersect1)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RawIntersect16)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TerrainTracer)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TerrainTracerThreads)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TerrainTracerShadows)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace skyrender

int main(int argc, char** argv) {
  // --with-4096 adds the heavy memory benchmark (it is not part of a default run).
  std::vector<char*> args;
  bool with_4096 = false;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--with-4096") == 0) with_4096 = true;
    else args.push_back(argv[i]);
  }
  if (with_4096)
    benchmark::RegisterBenchmark("BM_SceneMemory4096", skyrender::BM_SceneMemory4096)
        ->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
  int n = int(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
