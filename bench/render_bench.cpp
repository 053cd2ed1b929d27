// Frame-level benchmarks on the demo scene's first frame at 1280x720 (configs/scenes/demo.yaml).
//   BM_RawEmbree16/threads      rtcIntersect16 COHERENT on the renderer's primary rays (4x4 packets)
//   BM_RaycastPass/threads      the renderer's ray-cast pass (ray generation, packets, the ground
//                               sphere), shadows off: the same rays, so the ratio of the two rates
//                               is the renderer's share of Embree's limit (compare the CPU
//                               column of /1). Both report cpu_all_ms, the process's CPU per
//                               frame over all threads: /2 against /1 shows whether the second
//                               thread adds work even when the machine has no free core
//   BM_Frame/model/threads      ray cast + shade of a whole frame with each model (shadows on),
//                               counters raycast_ms and shade_ms; ratio to `none` from one run
//                               (on a shared machine compare the CPU column of /1: all the work)
//   BM_WriteExr, BM_WritePng    the writers (PNG includes the OCIO encode)
// Run: build/bench/render_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <sys/resource.h>

#include <cstring>
#include <filesystem>
#include <memory>

#include "core/config/scene_loader.h"
#include "core/output/display_encoder.h"
#include "core/output/image_writers.h"
#include "core/sky/model_registry.h"
#include "core/render/frame_plan.h"
#include "core/render/frame_renderer.h"
#include "core/scene/flight_path.h"
#include "core/shade/reference_lighting.h"
#include "raytrace/embree_scene.h"

namespace sr = skyrender;

namespace {

struct Fixture {
  sr::Scene scene;
  sr::Heightfield terrain;
  std::unique_ptr<sr::TerrainTracer> tracer;
  std::unique_ptr<sr::EmbreeScene> raw;
  std::unique_ptr<sr::Lighting> lighting;
  sr::FrameSetup setup;
  std::vector<sr::RayBatch> packets;  // the primary rays, 4x4 blocks in row-major block order

  Fixture() {
    scene = sr::load_scene(std::string(SKYRENDER_SOURCE_DIR) + "/configs/scenes/demo.yaml");
    terrain = sr::make_fbm_heightfield(scene.terrain.fbm);
    tracer = sr::TerrainTracer::create(terrain);
    raw = std::make_unique<sr::EmbreeScene>(terrain, sr::TerrainGeometryKind::kTriangles);
    lighting = std::make_unique<sr::Lighting>(sr::make_reference_lighting(scene.atmosphere, sr::default_cache_dir()));
    const sr::FlightPath flight(scene.flight, scene.sun);
    setup = sr::make_frame_setup(flight.pose(0.0), scene.camera.vertical_fov_deg, flight.sun(0.0));
    const sr::PinholeCamera cam(setup.pose, setup.vertical_fov_deg, kWidth, kHeight);
    const glm::dvec3 o = setup.pose.position_world;
    for (int by = 0; by < kHeight; by += 4)
      for (int bx = 0; bx < kWidth; bx += 4) {
        sr::RayBatch b;
        b.count = 16;
        int i = 0;
        for (int y = by; y < by + 4; ++y)
          for (int x = bx; x < bx + 4; ++x, ++i) {
            const glm::dvec3 d = cam.direction(x + 0.5, y + 0.5);
            b.org_x[i] = float(o.x), b.org_y[i] = float(o.y), b.org_z[i] = float(o.z);
            b.dir_x[i] = float(d.x), b.dir_y[i] = float(d.y), b.dir_z[i] = float(d.z);
            b.tnear[i] = 0.0f, b.tfar[i] = std::numeric_limits<float>::infinity();
          }
        packets.push_back(b);
      }
  }
  static constexpr int kWidth = 1280, kHeight = 720;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void report(benchmark::State& state, double rays) {
  state.counters["Mrays/s"] = benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

// CPU time of the whole process (every thread), ms: the benchmark's CPU column is the main
// thread's only. On the shared machine the second core is rarely free, so /2 against /1 in wall
// time says little; the CPU of all threads per frame says whether the work itself grew with the
// second thread (contention, imbalance spinning), which is what the scaling target depends on.
double process_cpu_ms() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

void BM_RawEmbree16(benchmark::State& state) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(0)));
  Fixture& f = fixture();
  const RTCScene scene = f.raw->scene();
  alignas(64) int valid[16];
  for (int& v : valid) v = -1;
  const double cpu0_ms = process_cpu_ms();
  for (auto _ : state) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, f.packets.size(), 64), [&](const tbb::blocked_range<std::size_t>& r) {
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
      for (std::size_t p = r.begin(); p < r.end(); ++p) {
        const sr::RayBatch& b = f.packets[p];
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
          rh.ray.time[k] = 0.0f, rh.ray.mask[k] = ~0u, rh.ray.id[k] = unsigned(k), rh.ray.flags[k] = 0;
          rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID, rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene, &context, &rh);
        benchmark::DoNotOptimize(rh.ray.tfar[0]);
      }
    });
  }
  state.counters["cpu_all_ms"] = (process_cpu_ms() - cpu0_ms) / double(state.iterations());
  report(state, double(Fixture::kWidth) * Fixture::kHeight);
}

void BM_RaycastPass(benchmark::State& state) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(0)));
  Fixture& f = fixture();
  sr::FrameRenderer renderer(Fixture::kWidth, Fixture::kHeight, &f.terrain, f.tracer.get(), *f.lighting, false, sr::Rgb(0.1f));
  double raycast_ms = 0;
  const double cpu0_ms = process_cpu_ms();
  for (auto _ : state) {
    const sr::FrameTimes t = renderer.cast(f.setup);
    raycast_ms = t.raycast_ms;
    state.SetIterationTime(t.raycast_ms / 1000.0);
  }
  state.counters["cpu_all_ms"] = (process_cpu_ms() - cpu0_ms) / double(state.iterations());
  state.counters["raycast_ms"] = raycast_ms;
  report(state, double(Fixture::kWidth) * Fixture::kHeight);
}

void BM_Frame(benchmark::State& state, const std::string& model_name) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(0)));
  Fixture& f = fixture();
  sr::FrameRenderer renderer(Fixture::kWidth, Fixture::kHeight, &f.terrain, f.tracer.get(), *f.lighting, true, sr::Rgb(0.1f));
  sr::ModelBuildOptions build;
  build.atmosphere = f.scene.atmosphere;
  std::unique_ptr<sr::AtmosphereModel> model;
  try {
    model = sr::make_model(model_name, build);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  sr::FrameImage image;
  renderer.render(f.setup, *model, image);  // warm-up: the model's per-frame set-up happens here
  double raycast_ms = 0, shade_ms = 0;
  for (auto _ : state) {
    const sr::FrameTimes t = renderer.render(f.setup, *model, image);
    raycast_ms += t.raycast_ms, shade_ms += t.shade_ms;
    state.SetIterationTime((t.raycast_ms + t.shade_ms) / 1000.0);
  }
  state.counters["raycast_ms"] = raycast_ms / double(state.iterations());
  state.counters["shade_ms"] = shade_ms / double(state.iterations());
}

void BM_WriteExr(benchmark::State& state) {
  sr::FrameImage image(Fixture::kWidth, Fixture::kHeight);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = sr::Rgb(float(i % 977) * 7.0f, 2000.0f, float(i % 311) * 11.0f);
  const auto path = std::filesystem::temp_directory_path() / "skyrender_bench.exr";
  for (auto _ : state) sr::write_exr(path.string(), image, {}, "piz");
  std::filesystem::remove(path);
}

void BM_WritePng(benchmark::State& state) {
  sr::FrameImage image(Fixture::kWidth, Fixture::kHeight);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = sr::Rgb(float(i % 977) * 7.0f, 2000.0f, float(i % 311) * 11.0f);
  const sr::DisplayEncoder encoder("", "sRGB", "Tone-mapped");
  std::vector<std::uint8_t> rgb8;
  const auto path = std::filesystem::temp_directory_path() / "skyrender_bench.png";
  for (auto _ : state) {
    encoder.encode(image, sr::DisplayEncoder::exposure_scale_for_ev100(12), rgb8);
    sr::write_png(path.string(), image.width, image.height, rgb8, {}, 1);
  }
  std::filesystem::remove(path);
}

}  // namespace

BENCHMARK(BM_RawEmbree16)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RaycastPass)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_Frame, none, std::string("none"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_Frame, hoffman_preetham, std::string("hoffman-preetham"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_Frame, nielsen, std::string("nielsen"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_Frame, preetham, std::string("preetham"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_Frame, thesis, std::string("thesis"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_Frame, precomputed, std::string("precomputed"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_Frame, reference, std::string("reference"))->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(3);
BENCHMARK(BM_WriteExr)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WritePng)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
