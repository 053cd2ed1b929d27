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
#include "core/common/earth.h"
#include "core/common/error.h"
#include "core/common/math_constants.h"
#include "core/output/display_encoder.h"
#include "core/output/image_writers.h"
#include "core/output/run_log.h"
#include "core/sky/model_registry.h"
#include "core/render/frame_renderer.h"
#include "core/render/frame_writer.h"
#include "core/scene/flight_path.h"
#include "core/shade/reference_lighting.h"
#include "raytrace/terrain_tracer.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }


// A frame's file is complete when it exists, has the expected size and all its pixels decode.
// skyrender renames files into place only when complete, but a copy, a full disk or another tool
// can leave a truncated file under the final name, and its header alone still reads.
bool frame_file_complete(const fs::path& path, int width, int height) {
  if (!fs::exists(path)) return false;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return false;
  const OIIO::ImageSpec& spec = in->spec();
  bool ok = spec.width == width && spec.height == height && spec.nchannels >= 3;
  if (ok) {
    std::vector<float> pixels(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
  }
  in->close();
  return ok;
}

std::unique_ptr<Heightfield> build_terrain(const TerrainSettings& t) {
  switch (t.kind) {
    case TerrainKind::kFbm: return std::make_unique<Heightfield>(make_fbm_heightfield(t.fbm));
    case TerrainKind::kHeightmap: return std::make_unique<Heightfield>(load_heightmap(t.heightmap));
    case TerrainKind::kNone: return nullptr;
  }
  return nullptr;
}

std::string format_eta(double seconds) {
  char buf[32];
  const int s = static_cast<int>(std::max(0.0, seconds));
  std::snprintf(buf, sizeof buf, "%d:%02d:%02d", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

}  // namespace

std::string frame_file_name(int frame, const char* extension) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "frame_%05d.%s", frame, extension);
  return buf;
}

SequenceResult render_sequence(const Scene& scene_in, const SequenceOptions& options, const std::atomic<bool>* stop) {
  const auto t_setup = Clock::now();
  Scene scene = scene_in;
  if (!options.out_dir.empty()) scene.output.dir = options.out_dir;
  if (!options.model.empty()) scene.model.name = options.model;
  if (options.width > 0) scene.output.width = options.width;
  if (options.height > 0) scene.output.height = options.height;
  const int width = scene.output.width, height = scene.output.height;

  // Which frames.
  SequenceResult result;
  result.frames_in_sequence = scene.frame_count();
  int first = 0, last = result.frames_in_sequence;
  if (options.frames) {
    first = std::max(0, options.frames->first);
    last = std::min(last, options.frames->second);
  }
  std::vector<int> frames;
  for (int f = first; f < last; ++f)
    if (f % options.shard_count == options.shard_index) frames.push_back(f);
  result.frames_selected = static_cast<int>(frames.size());

  // Once per sequence: the flight, the terrain and its BVH (none for a sky-only scene), lighting
  // tables, the model, the display transform.
  const FlightPath flight(scene.flight, scene.sun);
  const auto t_terrain = Clock::now();
  const std::unique_ptr<Heightfield> terrain = build_terrain(scene.terrain);
  const double terrain_ms = ms_since(t_terrain);
  // Every frame's camera must be above the ground and the terrain.
  for (int f : frames) {
    const glm::dvec3 p = flight.position_map_m(scene.frame_time_s(f));
    const double ground = terrain && terrain->contains(p.x, p.y) ? terrain->height_at(p.x, p.y) : 0.0;
    if (p.z <= ground)
      throw InputError(scene.source_file + ": flight: at frame " + std::to_string(f) + " (t = " + std::to_string(scene.frame_time_s(f)) +
                       " s) the camera is at altitude " + std::to_string(p.z) + " m, below the terrain (" + std::to_string(ground) + " m)");
  }
  const auto t_bvh = Clock::now();
  const std::unique_ptr<TerrainTracer> tracer = terrain ? TerrainTracer::create(*terrain) : nullptr;
  const double bvh_ms = ms_since(t_bvh);

  const auto t_lighting = Clock::now();
  const std::string cache_dir = scene.cache_dir.empty() ? default_cache_dir() : scene.cache_dir;
  const Lighting lighting = make_reference_lighting(scene.atmosphere, cache_dir);
  const double lighting_ms = ms_since(t_lighting);

  const auto t_model = Clock::now();
  ModelBuildOptions build;
  build.atmosphere = scene.atmosphere;
  build.settings = scene.model;
  build.cache_dir = cache_dir;
  const std::unique_ptr<AtmosphereModel> model = make_model(scene.model.name, build);
  const double model_ms = ms_since(t_model);

  std::unique_ptr<DisplayEncoder> encoder;
  if (scene.output.write_png) encoder = std::make_unique<DisplayEncoder>(scene.colour.ocio_config, scene.colour.display, scene.colour.view);
  const double exposure_scale = DisplayEncoder::exposure_scale_for_ev100(scene.colour.exposure_ev100);

  // Conditions of every selected frame, and the model's refusals, before anything is written.
  struct FramePlan {
    int frame;
    double time_s;
    FrameSetup setup;
    SunDirection sun;
  };
  std::vector<FramePlan> plans;
  for (int f : frames) {
    FramePlan plan{f, scene.frame_time_s(f), {}, {}};
    plan.setup.pose = flight.pose(plan.time_s);
    plan.setup.vertical_fov_deg = scene.camera.vertical_fov_deg;
    plan.sun = flight.sun(plan.time_s);
    plan.setup.sun_world = plan.sun.world();
    const glm::dvec3 up = earth::up(plan.setup.pose.position_world);
    plan.setup.conditions.observer_altitude_m = earth::altitude_m(plan.setup.pose.position_world);
    plan.setup.conditions.sun_zenith_rad = std::acos(std::clamp(glm::dot(up, plan.setup.sun_world), -1.0, 1.0));
    plan.setup.conditions.turbidity = scene.atmosphere.turbidity;
    if (const auto why = model->refuse(plan.setup.conditions))
      throw InputError(scene.source_file + ": model '" + scene.model.name + "' cannot render frame " + std::to_string(f) + ": " + *why);
    plans.push_back(plan);
  }

  std::error_code ec;
  fs::create_directories(scene.output.dir, ec);
  if (ec) throw RunError(scene.output.dir + ": cannot create the output folder: " + ec.message());
  const fs::path dir(scene.output.dir);
  // Shards of one sequence may run at once on many machines into one folder: each keeps its own
  // log (fps.shard-I-of-N.csv, run.shard-I-of-N.json) so that none overwrites another's rows;
  // the rows merge by concatenation (one header, sorted by frame).
  const std::string log_suffix = options.shard_count > 1
                                     ? ".shard-" + std::to_string(options.shard_index) + "-of-" + std::to_string(options.shard_count)
                                     : "";
  FrameLog log((dir / ("fps" + log_suffix + ".csv")).string());
  const double setup_ms = ms_since(t_setup);

  FrameRenderer renderer(width, height, terrain.get(), tracer.get(), lighting, scene.terrain.shadows,
                         Rgb(static_cast<float>(scene.atmosphere.ground_albedo)));
  FrameImage image(width, height);
  FrameWriter writer(scene.output, encoder.get(), exposure_scale, scene.colour.display + " / " + scene.colour.view);
  const auto t_loop = Clock::now();
  auto last_log_write = Clock::now();
  auto last_finish = t_loop;
  std::vector<double> totals_ms;
  // Frames rendered whose write is in flight: their fps.csv row is completed when it lands.
  std::map<int, FrameTiming> in_flight;
  auto land = [&](const std::optional<WriteDone>& done) {
    if (!done) return;
    FrameTiming timing = in_flight.at(done->frame);
    in_flight.erase(done->frame);
    timing.write_ms = done->write_ms;
    // Writes overlap the next frame's rendering: a frame's total is the wall time since the
    // previous frame landed, so that 1000 / total_ms is the sequence's throughput.
    timing.total_ms = std::chrono::duration<double, std::milli>(done->finished - last_finish).count();
    last_finish = done->finished;
    log.add(timing);
    totals_ms.push_back(timing.total_ms);
    ++result.frames_rendered;
  };

  for (std::size_t k = 0; k < plans.size(); ++k) {
    if (stop && stop->load()) {
      result.interrupted = true;
      break;
    }
    const FramePlan& plan = plans[k];
    FrameFiles files;
    files.frame = plan.frame;
    if (scene.output.write_exr) files.exr = dir / frame_file_name(plan.frame, "exr");
    if (scene.output.write_png) files.png = dir / frame_file_name(plan.frame, "png");
    if (options.resume && (files.exr.empty() || frame_file_complete(files.exr, width, height)) &&
        (files.png.empty() || frame_file_complete(files.png, width, height))) {
      ++result.frames_skipped;
      continue;
    }
    if (in_flight.empty()) last_finish = Clock::now();
    const FrameTimes times = renderer.render(plan.setup, *model, image);
    result.nonfinite_pixels += times.nonfinite_pixels;

    const CameraPose& pose = plan.setup.pose;
    Metadata meta = {
        {"Software", std::string("skyrender ") + SKYRENDER_VERSION},
        {"skyrender:model", model->name().data()},
        {"skyrender:model_identity", model->identity()},
        {"skyrender:scene", fs::path(scene.source_file).filename().string()},
        {"skyrender:frame", plan.frame},
        {"skyrender:time_s", static_cast<float>(plan.time_s)},
        {"skyrender:sun_zenith_deg", static_cast<float>(plan.sun.zenith_deg)},
        {"skyrender:sun_azimuth_deg", static_cast<float>(plan.sun.azimuth_deg)},
        {"skyrender:sun_zenith_at_observer_deg", static_cast<float>(plan.setup.conditions.sun_zenith_rad * kRadToDeg)},
        {"skyrender:turbidity", static_cast<float>(plan.setup.conditions.turbidity)},
        {"skyrender:observer_altitude_m", static_cast<float>(plan.setup.conditions.observer_altitude_m)},
        {"skyrender:camera_position_world_m", std::vector<float>{static_cast<float>(pose.position_world.x), static_cast<float>(pose.position_world.y),
                                                                  static_cast<float>(pose.position_world.z)}},
        {"skyrender:camera_forward", std::vector<float>{static_cast<float>(pose.forward.x), static_cast<float>(pose.forward.y), static_cast<float>(pose.forward.z)}},
        {"skyrender:camera_up", std::vector<float>{static_cast<float>(pose.up.x), static_cast<float>(pose.up.y), static_cast<float>(pose.up.z)}},
        {"skyrender:vertical_fov_deg", static_cast<float>(scene.camera.vertical_fov_deg)},
        {"skyrender:exposure_ev100", static_cast<float>(scene.colour.exposure_ev100)},
    };
    FrameTiming timing;
    timing.frame = plan.frame;
    timing.raycast_ms = times.raycast_ms;
    timing.shade_ms = times.shade_ms;
    in_flight[plan.frame] = timing;
    land(writer.submit(files, image, std::move(meta)));
    if (std::chrono::duration<double>(Clock::now() - last_log_write).count() > 1.0) {
      log.write();
      last_log_write = Clock::now();
    }
    if (options.progress) {
      const double elapsed_s = ms_since(t_loop) / 1000.0;
      const double fps = (result.frames_rendered + 1) / std::max(elapsed_s, 1e-9);
      const double eta_s = (plans.size() - k - 1) / std::max(fps, 1e-9);
      std::fprintf(stderr, "\rframe %zu/%zu  %.2f fps  ETA %s   ", k + 1, plans.size(), fps, format_eta(eta_s).c_str());
      std::fflush(stderr);
    }
  }
  land(writer.wait());
  if (options.progress) std::fprintf(stderr, "\n");
  log.write();

  // The summary.
  std::sort(totals_ms.begin(), totals_ms.end());
  const double median_ms = totals_ms.empty() ? 0.0 : totals_ms[totals_ms.size() / 2];
  JsonObject setup;
  setup.add("total_ms", setup_ms).add("terrain_ms", terrain_ms).add("bvh_build_ms", bvh_ms).add("lighting_ms", lighting_ms).add("model_ms", model_ms);
  JsonObject terrain_json;
  if (tracer) {
    const TerrainTracerStats st = tracer->stats();
    terrain_json.add("width", terrain->width).add("height", terrain->height).add("spacing_m", terrain->spacing_m)
        .add("primitives", static_cast<long>(st.primitives)).add("geometry", st.kind == TerrainGeometryKind::kGrid ? "grid" : "triangles")
        .add("memory_bytes", static_cast<long>(st.memory_bytes));
  } else {
    terrain_json.add("type", "none");
  }
  JsonObject run;
  run.add("skyrender_version", SKYRENDER_VERSION)
      .add("scene", scene.source_file)
      .add("model", model->name().data())
      .add("model_identity", model->identity())
      .add("width", width)
      .add("height", height)
      .add("threads", static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)))
      .add("fps", scene.flight.fps)
      .add("frames_in_sequence", result.frames_in_sequence)
      .add("frames_selected", result.frames_selected)
      .add("frames_rendered", result.frames_rendered)
      .add("frames_skipped", result.frames_skipped)
      .add("shard", std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count))
      .add("interrupted", result.interrupted)
      .add("model_rebuilds", static_cast<long>(model->rebuild_count()))
      .add("nonfinite_pixels", static_cast<long>(result.nonfinite_pixels))
      .add("frame_ms_median", median_ms)
      .add("fps_mean", totals_ms.empty() ? 0.0 : 1000.0 * totals_ms.size() / ms_since(t_loop))
      .add("wall_s", ms_since(t_setup) / 1000.0)
      .add("setup", setup)
      .add("terrain", terrain_json);
  write_file_atomically(dir / ("run" + log_suffix + ".json"), run.str() + "\n");
  return result;
}

}  // namespace skyrender
