// Frame-level benchmarks on the benchmark frame at 1280x720 (configs/bench/frame.yaml's first frame).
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
//   BM_FrameInMotion/model/threads  the same, each iteration the next frame of the flight (its
//                               altitude and sun change every frame): what a flight pays per frame;
//                               counter setup_ms: the model's per-frame set-up, the frame's time
//                               less that of the same frame rendered again right after (conditions
//                               unchanged); radiances, distance_sets (reference: the view table's
//                               node parts computed a frame, view_table.h); volume_blocks
//                               (precomputed: the in-scatter volume's blocks computed a frame,
//                               frame_tables.h)
//   BM_WriteExr/compression     the EXR writer on the demo's first frame (thesis), one thread
//   BM_DisplayEncode/table|exact the display encode (core/output/display_encoder.h), one thread
//   BM_WritePng/level           the PNG writer of its display values (libdeflate)
// Run: build/bench/render_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <sys/resource.h>

#include <chrono>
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
#include "core/sky/precomputed/precomputed_model.h"
#include "core/sky/reference/reference_model.h"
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

  std::vector<sr::FrameSetup> flight_setups;  // every frame of the flight, in order

  Fixture() {
    scene = sr::load_scene(std::string(SKYRENDER_SOURCE_DIR) + "/configs/bench/frame.yaml");
    terrain = sr::make_fbm_heightfield(scene.terrain.fbm);
    tracer = sr::TerrainTracer::create(terrain);
    raw = std::make_unique<sr::EmbreeScene>(terrain, sr::TerrainGeometryKind::kTriangles);
    lighting = std::make_unique<sr::Lighting>(sr::make_reference_lighting(scene.atmosphere, sr::default_cache_dir()));
    const sr::FlightPath flight(scene.flight, scene.sun);
    setup = sr::make_frame_setup(flight.pose(0.0), scene.camera.vertical_fov_deg, flight.sun(0.0));
    for (int k = 0; k < scene.frame_count(); ++k) {
      const double t = scene.frame_time_s(k);
      flight_setups.push_back(sr::make_frame_setup(flight.pose(t), scene.camera.vertical_fov_deg, flight.sun(t)));
    }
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

// BM_Frame (the first frame again and again: no per-frame set-up) and BM_FrameInMotion (the
// flight's frames in turn: every frame's altitude and sun differ from the last one's).
void frames(benchmark::State& state, const std::string& model_name, bool in_motion) {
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
  // Warm-up: tables built or loaded, and (still) the model's per-frame set-up.
  renderer.render(in_motion ? f.flight_setups.back() : f.setup, *model, image);
  const auto* reference = dynamic_cast<const sr::ReferenceModel*>(model.get());
  const auto* precomputed = dynamic_cast<const sr::PrecomputedModel*>(model.get());
  double raycast_ms = 0, shade_ms = 0, setup_ms = 0, radiances = 0, distance_sets = 0, volume_blocks = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    const sr::FrameSetup& setup = in_motion ? f.flight_setups[k++ % f.flight_setups.size()] : f.setup;
    const sr::FrameTimes t = renderer.render(setup, *model, image);
    raycast_ms += t.raycast_ms, shade_ms += t.shade_ms;
    if (in_motion) {
      // The same frame again, conditions unchanged, right after: what the frame costs without the
      // set-up (adjacent in time, so that the machine's drift cancels in the difference).
      const sr::FrameTimes again = renderer.render(setup, *model, image);
      setup_ms += (t.raycast_ms + t.shade_ms) - (again.raycast_ms + again.shade_ms);
      if (reference) {
        radiances += double(reference->view_table().radiances_computed());
        distance_sets += double(reference->view_table().distance_sets_computed());
      }
      if (precomputed) volume_blocks += double(precomputed->inscatter_blocks_ready());
    }
    state.SetIterationTime((t.raycast_ms + t.shade_ms) / 1000.0);
  }
  const double n = double(state.iterations());
  state.counters["raycast_ms"] = raycast_ms / n;
  state.counters["shade_ms"] = shade_ms / n;
  if (!in_motion) return;
  state.counters["setup_ms"] = setup_ms / n;
  if (reference) {
    state.counters["radiances"] = radiances / n;
    state.counters["distance_sets"] = distance_sets / n;
  }
  if (precomputed) state.counters["volume_blocks"] = volume_blocks / n;
}
void BM_Frame(benchmark::State& state, const std::string& model_name) { frames(state, model_name, false); }
void BM_FrameInMotion(benchmark::State& state, const std::string& model_name) { frames(state, model_name, true); }

// precomputed's per-frame tables at a new observer every iteration (the flight's conditions in
// turn): prepare() (the sky slice, the transmittance table) and then the whole in-scatter volume,
// which a frame computes only in part (BM_FrameInMotion's volume_blocks); counters prepare_ms and
// volume_ms, block_us (one block of the volume, derived).
void BM_PrecomputedFrameTables(benchmark::State& state) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(0)));
  Fixture& f = fixture();
  sr::ModelBuildOptions build;
  build.atmosphere = f.scene.atmosphere;
  const auto model = sr::make_model("precomputed", build);
  auto& m = dynamic_cast<sr::PrecomputedModel&>(*model);
  std::size_t k = 0;
  double prepare_ms = 0, volume_ms = 0;
  const auto conditions = [&](std::size_t i) { return f.flight_setups[i % f.flight_setups.size()].conditions; };
  m.prepare(conditions(f.flight_setups.size() - 1));
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    m.prepare(conditions(k++));
    const auto t1 = std::chrono::steady_clock::now();
    m.fill_inscatter_volume();
    const auto t2 = std::chrono::steady_clock::now();
    prepare_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    volume_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
    state.SetIterationTime(std::chrono::duration<double>(t2 - t0).count());
  }
  const double n = double(state.iterations());
  state.counters["prepare_ms"] = prepare_ms / n;
  state.counters["volume_ms"] = volume_ms / n;
  state.counters["block_us"] = 1000.0 * volume_ms / n / double(m.inscatter_blocks());
}

// The demo's first frame rendered with `thesis` (what a flight writes), for the writers.
const sr::FrameImage& rendered_frame() {
  static const sr::FrameImage image = [] {
    Fixture& f = fixture();
    sr::FrameRenderer renderer(Fixture::kWidth, Fixture::kHeight, &f.terrain, f.tracer.get(), *f.lighting, true, sr::Rgb(0.1f));
    sr::ModelBuildOptions build;
    build.atmosphere = f.scene.atmosphere;
    const auto model = sr::make_model("thesis", build);
    sr::FrameImage im;
    renderer.render(f.setup, *model, im);
    return im;
  }();
  return image;
}

// EXR of the rendered frame, one thread, by compression; counter: the file's bytes.
void BM_WriteExr(benchmark::State& state, const std::string& compression) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
  const sr::FrameImage& image = rendered_frame();
  const auto path = std::filesystem::temp_directory_path() / "skyrender_bench.exr";
  const double cpu0_ms = process_cpu_ms();
  for (auto _ : state) sr::write_exr(path.string(), image, {}, compression);
  state.counters["cpu_all_ms"] = (process_cpu_ms() - cpu0_ms) / double(state.iterations());
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}

// The display encode of the rendered frame, one thread: the table or every pixel through OCIO.
void BM_DisplayEncode(benchmark::State& state, bool exact) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
  const sr::FrameImage& image = rendered_frame();
  const sr::DisplayEncoder encoder("", "sRGB", "Tone-mapped");
  std::vector<std::uint8_t> rgb8;
  const double cpu0_ms = process_cpu_ms();
  for (auto _ : state) {
    if (exact) encoder.encode_exact(image, sr::DisplayEncoder::exposure_scale_for_ev100(12), rgb8);
    else encoder.encode(image, sr::DisplayEncoder::exposure_scale_for_ev100(12), rgb8);
  }
  state.counters["cpu_all_ms"] = (process_cpu_ms() - cpu0_ms) / double(state.iterations());
}

// The PNG of the rendered frame's display values (libdeflate, level 1); counter: the file's bytes.
void BM_WritePng(benchmark::State& state) {
  const sr::FrameImage& image = rendered_frame();
  const sr::DisplayEncoder encoder("", "sRGB", "Tone-mapped");
  std::vector<std::uint8_t> rgb8;
  encoder.encode(image, sr::DisplayEncoder::exposure_scale_for_ev100(12), rgb8);
  const auto path = std::filesystem::temp_directory_path() / "skyrender_bench.png";
  const double cpu0_ms = process_cpu_ms();
  for (auto _ : state) sr::write_png(path.string(), image.width, image.height, rgb8, {}, static_cast<int>(state.range(0)));
  state.counters["cpu_all_ms"] = (process_cpu_ms() - cpu0_ms) / double(state.iterations());
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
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
BENCHMARK_CAPTURE(BM_Frame, reference, std::string("reference"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_FrameInMotion, none, std::string("none"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_FrameInMotion, thesis, std::string("thesis"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_FrameInMotion, precomputed, std::string("precomputed"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_FrameInMotion, reference, std::string("reference"))->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK(BM_PrecomputedFrameTables)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseManualTime();
BENCHMARK_CAPTURE(BM_WriteExr, none, std::string("none"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteExr, rle, std::string("rle"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteExr, zips, std::string("zips"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteExr, zip, std::string("zip"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteExr, zip1, std::string("zip:1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteExr, piz, std::string("piz"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteExr, dwaa, std::string("dwaa"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DisplayEncode, table, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DisplayEncode, exact, true)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WritePng)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
