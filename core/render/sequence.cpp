#include "core/render/sequence.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include <OpenImageIO/imageio.h>
#include <tbb/global_control.h>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/math_constants.h"
#include "core/common/stopwatch.h"
#include "core/output/display_encoder.h"
#include "core/output/image_writers.h"
#include "core/output/run_log.h"
#include "core/sky/model_registry.h"
#include "core/render/frame_plan.h"
#include "core/render/frame_renderer.h"
#include "core/render/frame_writer.h"
#include "core/scene/flight_path.h"
#include "core/scene/limits.h"
#include "core/shade/reference_lighting.h"
#include "raytrace/terrain_tracer.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;
using Clock = Stopwatch::Clock;

// Milliseconds since t0 (core/common/stopwatch.h).
double ms_since(Clock::time_point t0) { return Stopwatch::ms_between(t0, Clock::now()); }


// A frame's file is complete when it exists, has the expected size and all its pixels decode.
// skyrender renames files into place only when complete, but a copy, a full disk or another tool
// can leave a truncated file under the final name, and its header alone still reads.
// An EXR must also hold exactly the channels asked for (`channels`: the beauty and the AOV
// layers), so that a resume with other layers re-renders it; 0: any RGB image (a PNG).
bool frame_file_complete(const fs::path& path, int width, int height, int channels = 0) {
  if (!fs::exists(path)) return false;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return false;
  const OIIO::ImageSpec& spec = in->spec();
  bool ok = spec.width == width && spec.height == height && (channels == 0 ? spec.nchannels >= 3 : spec.nchannels == channels);
  if (ok) {
    std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
  }
  in->close();
  return ok;
}

std::string format_eta(double seconds) {
  char buf[32];
  const int s = static_cast<int>(std::max(0.0, seconds));
  std::snprintf(buf, sizeof buf, "%d:%02d:%02d", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

// What the once-per-sequence steps took, for run.json.
struct SetupTimes {
  double terrain_ms = 0.0, bvh_ms = 0.0, lighting_ms = 0.0, model_ms = 0.0, total_ms = 0.0;
};

// One selected frame: its time, pose, sun and conditions at the observer.
struct FramePlan {
  int frame;
  double time_s;
  FrameSetup setup;
  SunDirection sun;
};

// The command line's values replace the scene's. Each is checked against the limits of the scene
// key it replaces (core/scene/limits.h), first of all: a bad override costs nothing and leaves
// nothing behind.
Scene apply_overrides(const Scene& scene_in, const SequenceOptions& o) {
  Scene scene = scene_in;
  if (o.out_dir) {
    if (o.out_dir->empty()) throw InputError("--out: expected a folder name, found an empty string");
    scene.output.dir = *o.out_dir;
  }
  if (o.model) {
    find_model(*o.model, "--model");  // unknown or unavailable: the nearest name suggested
    scene.model.name = *o.model;
  }
  if (o.width) check_option_range("--width", *o.width, kMinFrameSide_px, kMaxFrameSide_px);
  if (o.height) check_option_range("--height", *o.height, kMinFrameSide_px, kMaxFrameSide_px);
  scene.output.width = o.width.value_or(scene.output.width);
  scene.output.height = o.height.value_or(scene.output.height);
  if (o.width || o.height) {
    if (const auto why = frame_size_problem(scene.output.width, scene.output.height)) {
      // Name what the user typed, and where the other side came from when it is the scene's.
      std::string given;
      if (o.width) given += "--width " + std::to_string(*o.width);
      if (o.height) given += std::string(given.empty() ? "" : " ") + "--height " + std::to_string(*o.height);
      if (!o.width) given += " (with output.width " + std::to_string(scene.output.width) + " of " + scene.source_file + ")";
      if (!o.height) given += " (with output.height " + std::to_string(scene.output.height) + " of " + scene.source_file + ")";
      throw InputError(given + ": " + *why);
    }
  }
  if (o.formats) {
    const ImageFormats formats = parse_formats_option(*o.formats);
    scene.output.write_exr = formats.exr;
    scene.output.write_png = formats.png;
  }
  if (o.aovs) scene.output.aovs = parse_aovs_option(*o.aovs);
  // The layers are EXR channels: layers without an EXR to hold them are a mistake, not a no-op.
  if (scene.output.aovs.any() && !scene.output.write_exr) {
    if (o.aovs && o.formats) throw InputError("--aovs " + *o.aovs + ": the layers go into the EXR, and --formats " + *o.formats + " writes no EXR");
    if (o.aovs) throw InputError("--aovs " + *o.aovs + ": the layers go into the EXR, and output.formats of " + scene.source_file + " writes no EXR");
    throw InputError((o.formats ? "--formats " + *o.formats : scene.source_file + ": output.formats") + ": writes no EXR for the layers of output.aovs of " + scene.source_file +
                     " (--aovs none drops them)");
  }
  // create_directories would fail on a file there only after the terrain and tables were built,
  // and as a failure while running (exit 3) rather than the bad input it is.
  std::error_code ec;
  if (fs::exists(scene.output.dir, ec) && !fs::is_directory(scene.output.dir, ec))
    throw InputError((o.out_dir ? "--out " + scene.output.dir : scene.source_file + ": output.dir " + scene.output.dir) +
                     ": exists and is not a folder");
  return scene;
}

// The frames to render: the range, then the shard. Before anything is built, so that a range
// that starts beyond the sequence is refused (it used to render nothing, silently).
std::vector<int> select_frames(const SequenceOptions& o, int frame_count) {
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw InputError("--shard " + std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count) + ": expected I/N with 0 <= I < N");
  int first = 0, last = frame_count;
  if (o.frames) {
    if (const auto why = frame_range_problem(o.frames->first, o.frames->second, frame_count))
      throw InputError("--frames " + std::to_string(o.frames->first) + ":" + std::to_string(o.frames->second) + ": " + *why);
    first = o.frames->first;
    last = std::min(last, o.frames->second);  // beyond the end: up to the last frame
  }
  std::vector<int> frames;
  for (int f = first; f < last; ++f)
    if (f % o.shard_count == o.shard_index) frames.push_back(f);
  return frames;
}

// The model and its verdict on every selected frame. First of the things built: the conditions
// need only the flight, not the terrain, so a model that refuses the sequence is said before the
// terrain, its BVH and the lighting tables cost seconds.
std::unique_ptr<AtmosphereModel> build_model_and_check_refusals(const Scene& scene, const FlightPath& flight, const std::vector<int>& frames,
                                                                const std::string& cache_dir, std::vector<FramePlan>& plans,
                                                                SetupTimes& times) {
  const auto t_model = Clock::now();
  ModelBuildOptions build;
  build.atmosphere = scene.atmosphere;
  build.settings = scene.model;
  build.cache_dir = cache_dir;
  std::unique_ptr<AtmosphereModel> model = make_model(scene.model.name, build);
  times.model_ms = ms_since(t_model);

  for (int f : frames) {
    const double time_s = scene.frame_time_s(f);
    const SunDirection sun = flight.sun(time_s);
    FramePlan plan{f, time_s, make_frame_setup(flight.pose(time_s), scene.camera.vertical_fov_deg, sun), sun};
    if (const auto why = model->refuse(plan.setup.conditions))
      throw InputError(scene.source_file + ": model '" + scene.model.name + "' cannot render frame " + std::to_string(f) + ": " + *why);
    plans.push_back(plan);
  }
  return model;
}

// The heightfield (none for a sky-only scene).
std::unique_ptr<Heightfield> build_terrain(const TerrainSettings& t, SetupTimes& times) {
  const auto t0 = Clock::now();
  std::unique_ptr<Heightfield> terrain;
  switch (t.kind) {
    case TerrainKind::kFbm: terrain = std::make_unique<Heightfield>(make_fbm_heightfield(t.fbm)); break;
    case TerrainKind::kHeightmap: terrain = std::make_unique<Heightfield>(load_heightmap(t.heightmap)); break;
    case TerrainKind::kNone: break;
  }
  times.terrain_ms = ms_since(t0);
  return terrain;
}

// Every selected frame's camera must be above the ground and the terrain. It needs the heights,
// so it follows the terrain, and it precedes the BVH, the slowest build of a large terrain.
void check_camera_above_terrain(const Scene& scene, const FlightPath& flight, const std::vector<int>& frames, const Heightfield* terrain) {
  for (int f : frames) {
    const glm::dvec3 p = flight.position_map_m(scene.frame_time_s(f));
    const double ground = terrain && terrain->contains(p.x, p.y) ? terrain->height_at(p.x, p.y) : 0.0;
    if (p.z <= ground)
      throw InputError(scene.source_file + ": flight: at frame " + std::to_string(f) + " (t = " + std::to_string(scene.frame_time_s(f)) +
                       " s) the camera is at altitude " + std::to_string(p.z) + " m, below the terrain (" + std::to_string(ground) + " m)");
  }
}

// The terrain's BVH, once the scene is known to be renderable.
std::unique_ptr<TerrainTracer> build_bvh(const Heightfield* terrain, SetupTimes& times) {
  const auto t0 = Clock::now();
  std::unique_ptr<TerrainTracer> tracer = terrain ? TerrainTracer::create(*terrain) : nullptr;
  times.bvh_ms = ms_since(t0);
  return tracer;
}

// The lighting of lit objects (sun transmittance, sky irradiance), the same for every model.
Lighting build_lighting(const Scene& scene, const std::string& cache_dir, SetupTimes& times) {
  const auto t0 = Clock::now();
  Lighting lighting = make_reference_lighting(scene.atmosphere, cache_dir);
  times.lighting_ms = ms_since(t0);
  return lighting;
}

// The output folder, the last step before the loop: everything that can refuse the sequence has
// run, so a refused render leaves no folder behind. Shards of one sequence may run at once on
// many machines into one folder: each keeps its own log (fps.shard-I-of-N.csv,
// run.shard-I-of-N.json) so that none overwrites another's rows; the rows merge by concatenation
// (one header, sorted by frame).
std::string open_output_dir(const Scene& scene, const SequenceOptions& options) {
  std::error_code ec;
  fs::create_directories(scene.output.dir, ec);
  if (ec) throw RunError(scene.output.dir + ": cannot create the output folder: " + ec.message());
  return options.shard_count > 1 ? ".shard-" + std::to_string(options.shard_index) + "-of-" + std::to_string(options.shard_count) : "";
}

// What the loop measured, for run.json.
struct LoopTimes {
  std::vector<double> totals_ms;  // per frame rendered, sorted
  Clock::time_point start;
};

// The things every frame uses, built once.
struct SequenceWorld {
  const Scene& scene;
  const std::vector<FramePlan>& plans;
  AtmosphereModel& model;
  const Heightfield* terrain;
  const TerrainTracer* tracer;
  const Lighting& lighting;
  const DisplayEncoder* encoder;
  double exposure_scale;
  fs::path dir;
  AtmosphereKeys atmosphere_honoured;  // the model's registry entry says which keys it honours
};

Metadata frame_metadata(const SequenceWorld& w, const FramePlan& plan) {
  const Scene& scene = w.scene;
  const CameraPose& pose = plan.setup.pose;
  return {
      {"Software", std::string("skyrender ") + SKYRENDER_VERSION},
      {"skyrender:model", w.model.name().data()},
      {"skyrender:model_identity", w.model.identity()},
      {"skyrender:scene", fs::path(scene.source_file).filename().string()},
      {"skyrender:frame", plan.frame},
      {"skyrender:time_s", static_cast<float>(plan.time_s)},
      {"skyrender:sun_zenith_deg", static_cast<float>(plan.sun.zenith_deg)},
      {"skyrender:sun_azimuth_deg", static_cast<float>(plan.sun.azimuth_deg)},
      {"skyrender:sun_zenith_at_observer_deg", static_cast<float>(plan.setup.conditions.sun_zenith_rad * kRadToDeg)},
      {"skyrender:turbidity", static_cast<float>(scene.atmosphere.turbidity)},
      // Every atmosphere key, split by what the model honours (its registry entry).
      {"skyrender:atmosphere_used", atmosphere_keys_text(scene.atmosphere, w.atmosphere_honoured)},
      {"skyrender:atmosphere_ignored", atmosphere_keys_text(scene.atmosphere, ~w.atmosphere_honoured & kAllAtmosphereKeys)},
      {"skyrender:observer_altitude_m", static_cast<float>(plan.setup.conditions.observer_altitude_m)},
      {"skyrender:camera_position_world_m", std::vector<float>{static_cast<float>(pose.position_world.x), static_cast<float>(pose.position_world.y),
                                                                static_cast<float>(pose.position_world.z)}},
      {"skyrender:camera_forward", std::vector<float>{static_cast<float>(pose.forward.x), static_cast<float>(pose.forward.y), static_cast<float>(pose.forward.z)}},
      {"skyrender:camera_up", std::vector<float>{static_cast<float>(pose.up.x), static_cast<float>(pose.up.y), static_cast<float>(pose.up.z)}},
      {"skyrender:vertical_fov_deg", static_cast<float>(scene.camera.vertical_fov_deg)},
      {"skyrender:exposure_ev100", static_cast<float>(scene.colour.exposure_ev100)},
  };
}

// The frame loop: render, hand to the writer (which overlaps the next frame), log, progress.
// `stop` is polled between frames so that an interrupted run leaves only complete frames.
LoopTimes render_frames(const SequenceWorld& w, const SequenceOptions& options, const std::string& log_suffix, const std::atomic<bool>* stop,
                        SequenceResult& result) {
  const Scene& scene = w.scene;
  const int width = scene.output.width, height = scene.output.height;
  FrameLog log((w.dir / ("fps" + log_suffix + ".csv")).string());
  FrameRenderer renderer(width, height, w.terrain, w.tracer, w.lighting, scene.terrain.shadows,
                         Rgb(static_cast<float>(scene.atmosphere.ground_albedo)));
  FrameImage image(width, height);
  const AovSet& aovs = scene.output.aovs;  // allocated only when asked for
  if (aovs.any()) image.allocate_aovs(aovs.depth, aovs.transmittance, aovs.inscatter, aovs.object, aovs.hit);
  const int exr_channels = 3 + (aovs.depth ? 1 : 0) + 3 * ((aovs.transmittance ? 1 : 0) + (aovs.inscatter ? 1 : 0) + (aovs.object ? 1 : 0)) +
                           (aovs.hit ? 1 : 0);
  // The writer sized for the render's threads (FrameWriter::workers_for); the bytes do not depend
  // on it (frame_writer_tests).
  const int render_threads = static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  const int write_workers = FrameWriter::workers_for(render_threads);
  FrameWriter writer(scene.output, w.encoder, w.exposure_scale, scene.colour.display + " / " + scene.colour.view,
                     FrameWriter::depth_for(write_workers), write_workers);
  LoopTimes loop;
  loop.start = Clock::now();
  auto last_log_write = Clock::now();
  auto last_finish = loop.start;
  // Frames rendered whose write is in flight: their fps.csv row is completed when it lands.
  std::map<int, FrameTiming> in_flight;
  auto land_one = [&](const WriteDone* done) {
    FrameTiming timing = in_flight.at(done->frame);
    in_flight.erase(done->frame);
    timing.write_ms = done->write_ms;
    // Writes overlap the next frame's rendering: a frame's total is the wall time since the
    // previous frame landed, so that 1000 / total_ms is the sequence's throughput.
    // (Frames land in order; a frame's jobs may end before its predecessor's.)
    const auto finished = std::max(last_finish, done->finished);
    timing.total_ms = Stopwatch::ms_between(last_finish, finished);
    last_finish = finished;
    log.add(timing);
    loop.totals_ms.push_back(timing.total_ms);
    ++result.frames_rendered;
  };
  auto land = [&](const std::vector<WriteDone>& done) {
    for (const WriteDone& d : done) land_one(&d);
  };

  for (std::size_t k = 0; k < w.plans.size(); ++k) {
    if (stop && stop->load()) {
      result.interrupted = true;
      break;
    }
    const FramePlan& plan = w.plans[k];
    FrameFiles files;
    files.frame = plan.frame;
    if (scene.output.write_exr) files.exr = w.dir / frame_file_name(plan.frame, "exr");
    if (scene.output.write_png) files.png = w.dir / frame_file_name(plan.frame, "png");
    // A frame with no files (--formats none) is never complete: it is rendered for its timing.
    const bool has_files = !files.exr.empty() || !files.png.empty();
    if (options.resume && has_files && (files.exr.empty() || frame_file_complete(files.exr, width, height, exr_channels)) &&
        (files.png.empty() || frame_file_complete(files.png, width, height))) {
      ++result.frames_skipped;
      continue;
    }
    if (in_flight.empty()) last_finish = Clock::now();
    const FrameTimes times = renderer.render(plan.setup, w.model, image);
    result.nonfinite_pixels += times.nonfinite_pixels;

    FrameTiming timing;
    timing.frame = plan.frame;
    timing.raycast_ms = times.raycast_ms;
    timing.shade_ms = times.shade_ms;
    in_flight[plan.frame] = timing;
    land(writer.submit(files, image, frame_metadata(w, plan)));
    if (std::chrono::duration<double>(Clock::now() - last_log_write).count() > 1.0) {
      log.write();
      last_log_write = Clock::now();
    }
    if (options.progress) {
      const double elapsed_s = ms_since(loop.start) / 1000.0;
      const double fps = (result.frames_rendered + 1) / std::max(elapsed_s, 1e-9);
      const double eta_s = (w.plans.size() - k - 1) / std::max(fps, 1e-9);
      std::fprintf(stderr, "\rframe %zu/%zu  %.2f fps  ETA %s   ", k + 1, w.plans.size(), fps, format_eta(eta_s).c_str());
      std::fflush(stderr);
    }
  }
  land(writer.wait());
  if (options.progress) std::fprintf(stderr, "\n");
  log.write();
  std::sort(loop.totals_ms.begin(), loop.totals_ms.end());
  return loop;
}

// run.json: the sequence's summary, written last (atomically) so that its presence means the run
// finished or was interrupted cleanly.
void write_run_summary(const SequenceWorld& w, const SequenceOptions& options, const std::string& log_suffix, const SetupTimes& setup_times,
                       const LoopTimes& loop, Clock::time_point t_setup, const SequenceResult& result) {
  const Scene& scene = w.scene;
  const std::vector<double>& totals_ms = loop.totals_ms;
  const double median_ms = totals_ms.empty() ? 0.0 : totals_ms[totals_ms.size() / 2];
  JsonObject setup;
  setup.add("total_ms", setup_times.total_ms)
      .add("terrain_ms", setup_times.terrain_ms)
      .add("bvh_build_ms", setup_times.bvh_ms)
      .add("lighting_ms", setup_times.lighting_ms)
      .add("model_ms", setup_times.model_ms);
  JsonObject terrain_json;
  if (w.tracer) {
    const TerrainTracerStats st = w.tracer->stats();
    terrain_json.add("width", w.terrain->width).add("height", w.terrain->height).add("spacing_m", w.terrain->spacing_m)
        .add("primitives", static_cast<long>(st.primitives)).add("geometry", st.kind == TerrainGeometryKind::kGrid ? "grid" : "triangles")
        .add("memory_bytes", static_cast<long>(st.memory_bytes));
  } else {
    terrain_json.add("type", "none");
  }
  JsonObject run;
  run.add("skyrender_version", SKYRENDER_VERSION)
      .add("scene", scene.source_file)
      .add("model", w.model.name().data())
      .add("model_identity", w.model.identity())
      .add("atmosphere_used", atmosphere_keys_text(scene.atmosphere, w.atmosphere_honoured))
      .add("atmosphere_ignored", atmosphere_keys_text(scene.atmosphere, ~w.atmosphere_honoured & kAllAtmosphereKeys))
      .add("width", scene.output.width)
      .add("height", scene.output.height)
      .add("threads", static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)))
      .add("fps", scene.flight.fps)
      .add("frames_in_sequence", result.frames_in_sequence)
      .add("frames_selected", result.frames_selected)
      .add("frames_rendered", result.frames_rendered)
      .add("frames_skipped", result.frames_skipped)
      .add("shard", std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count))
      .add("interrupted", result.interrupted)
      .add("model_rebuilds", static_cast<long>(w.model.rebuild_count()))
      .add("nonfinite_pixels", static_cast<long>(result.nonfinite_pixels))
      .add("frame_ms_median", median_ms)
      .add("fps_mean", totals_ms.empty() ? 0.0 : 1000.0 * totals_ms.size() / ms_since(loop.start))
      .add("wall_s", ms_since(t_setup) / 1000.0)
      .add("setup", setup)
      .add("terrain", terrain_json);
  write_file_atomically(w.dir / ("run" + log_suffix + ".json"), run.str() + "\n");
}

}  // namespace

std::string frame_file_name(int frame, const char* extension) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frame_%05d.%s", frame, extension);
  return buf;
}

SequenceResult render_sequence(const Scene& scene_in, const SequenceOptions& options, const std::atomic<bool>* stop) {
  const auto t_setup = Clock::now();
  // Cheap checks first, then the builds from the quickest refusal to the slowest build; nothing is
  // written before the output folder is opened, after every refusal.
  const Scene scene = apply_overrides(scene_in, options);
  SequenceResult result;
  result.frames_in_sequence = scene.frame_count();
  const std::vector<int> frames = select_frames(options, result.frames_in_sequence);
  result.frames_selected = static_cast<int>(frames.size());

  SetupTimes times;
  const FlightPath flight(scene.flight, scene.sun);
  const std::string cache_dir = scene.cache_dir.empty() ? default_cache_dir() : scene.cache_dir;
  std::vector<FramePlan> plans;
  const std::unique_ptr<AtmosphereModel> model = build_model_and_check_refusals(scene, flight, frames, cache_dir, plans, times);
  const std::unique_ptr<Heightfield> terrain = build_terrain(scene.terrain, times);
  check_camera_above_terrain(scene, flight, frames, terrain.get());
  const std::unique_ptr<TerrainTracer> tracer = build_bvh(terrain.get(), times);
  const Lighting lighting = build_lighting(scene, cache_dir, times);
  // The display transform checks the OCIO display and view (bad input): before the folder too.
  std::unique_ptr<DisplayEncoder> encoder;
  if (scene.output.write_png) encoder = std::make_unique<DisplayEncoder>(scene.colour.ocio_config, scene.colour.display, scene.colour.view);

  const std::string log_suffix = open_output_dir(scene, options);
  times.total_ms = ms_since(t_setup);
  const SequenceWorld world{scene,  plans, *model, terrain.get(), tracer.get(), lighting, encoder.get(),
                            DisplayEncoder::exposure_scale_for_ev100(scene.colour.exposure_ev100), fs::path(scene.output.dir),
                            find_model(model->name()).honours};
  const LoopTimes loop = render_frames(world, options, log_suffix, stop, result);
  write_run_summary(world, options, log_suffix, times, loop, t_setup, result);
  return result;
}

}  // namespace skyrender
