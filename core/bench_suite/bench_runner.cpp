#include "core/bench_suite/bench_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include <tbb/global_control.h>

#include "core/bench_suite/error_metrics.h"
#include "core/common/atomic_file.h"
#include "core/common/earth.h"
#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/compare/de2000_image.h"
#include "core/output/display_encoder.h"
#include "core/output/image_writers.h"
#include "core/output/run_log.h"
#include "core/sky/model_registry.h"
#include "core/render/frame_plan.h"
#include "core/render/frame_renderer.h"
#include "core/scene/flight_path.h"
#include "core/shade/reference_lighting.h"
#include "raytrace/terrain_tracer.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;


double median_of(std::vector<double> v) { return percentile_nearest_rank(v, 50.0); }

std::string turbidity_key(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "T%g", t);
  return buf;
}

// ---- what is built once per suite -----------------------------------------------------------

struct SuiteWorld {
  std::unique_ptr<Heightfield> terrain;
  std::unique_ptr<TerrainTracer> tracer;
  double terrain_ms = 0.0, bvh_ms = 0.0;
};

// The terrain and its BVH; every camera must be above the terrain.
SuiteWorld build_world(const BenchSuite& suite) {
  SuiteWorld w;
  Stopwatch t0;
  w.terrain = std::make_unique<Heightfield>(make_fbm_heightfield(suite.terrain));
  w.terrain_ms = t0.elapsed_ms();
  for (const BenchScene& sc : suite.scenes) {
    const double ground = w.terrain->contains(sc.x_m, sc.y_m) ? w.terrain->height_at(sc.x_m, sc.y_m) : 0.0;
    if (sc.altitude_m <= ground)
      throw InputError(suite_location(suite, sc) + ": the camera at altitude " + std::to_string(sc.altitude_m) +
                       " m is below the terrain (" + std::to_string(ground) + " m at x_m, y_m)");
  }
  t0.restart();
  w.tracer = TerrainTracer::create(*w.terrain);
  w.bvh_ms = t0.elapsed_ms();
  return w;
}

// The suite's models, each built once per turbidity (as the renderer would build it for a scene
// of that turbidity); a model make_model cannot build (not in this build, no LUT) is skipped.
class ModelSet {
 public:
  ModelSet(const BenchSuite& suite, bool progress) : suite_(suite), progress_(progress) {
    build_.cache_dir = suite.cache_dir.empty() ? default_cache_dir() : suite.cache_dir;
  }
  const std::string& cache_dir() const { return build_.cache_dir; }

  // nullptr when the model is skipped.
  AtmosphereModel* get(const std::string& name, double turbidity) {
    if (unavailable_.count(name)) return nullptr;
    auto& slot = models_[{name, turbidity}];
    if (slot) return slot.get();
    build_.atmosphere = suite_.atmosphere;
    build_.atmosphere.turbidity = turbidity;
    const Stopwatch t0;
    try {
      slot = make_model(name, build_);
    } catch (const std::exception& e) {
      unavailable_.insert(name);
      skipped_.push_back({name, e.what()});
      if (progress_) std::fprintf(stderr, "\r\033[Kskyrender bench: skipping model '%s': %s\n", name.c_str(), e.what());
      return nullptr;
    }
    build_ms_["build_ms_" + name + "_" + turbidity_key(turbidity)] = t0.elapsed_ms();
    return slot.get();
  }
  const std::vector<BenchSkippedModel>& skipped() const { return skipped_; }
  const std::map<std::string, double>& build_ms() const { return build_ms_; }

 private:
  const BenchSuite& suite_;
  bool progress_;
  ModelBuildOptions build_;
  std::map<std::pair<std::string, double>, std::unique_ptr<AtmosphereModel>> models_;
  std::set<std::string> unavailable_;
  std::vector<BenchSkippedModel> skipped_;
  std::map<std::string, double> build_ms_;
};

// ---- one scene --------------------------------------------------------------------------------

FrameSetup scene_setup(const BenchSuite& suite, const BenchScene& sc) {
  const glm::dvec3 position = earth::map_to_world(sc.x_m, sc.y_m, sc.altitude_m);
  return make_frame_setup(from_angles(position, sc.heading_deg, sc.pitch_deg, 0.0), suite.vertical_fov_deg,
                          SunDirection{sc.sun_zenith_deg, sc.sun_azimuth_deg});
}

struct ModelRun {  // one model on one scene
  AtmosphereModel* model = nullptr;
  BenchRow row;
  double setup_prepare_ms = 0.0;
  std::vector<double> raycast_ms, shade_ms;
  FrameImage image;                // the last frame
  std::vector<std::uint8_t> rgb8;  // its display encoding
  bool ok() const { return row.status == "ok"; }
};

// Refusal, prepare (timed alone, see docs/bench.md), warm-up frames.
void prepare_model(ModelRun& run, const FrameSetup& setup, FrameRenderer& renderer, int warmup_frames) {
  if (const auto why = run.model->refuse(setup.conditions)) {
    run.row.status = "refused", run.row.note = *why;
    return;
  }
  // Neighbouring conditions first, so that the timed prepare always rebuilds (two scenes may share
  // conditions) and one-time work (a solver's tables for a new turbidity) is not counted in it.
  SkyConditions near = setup.conditions;
  near.observer_altitude_m += near.observer_altitude_m > 1000.0 ? -1.0 : 1.0;
  Stopwatch t0;
  if (!run.model->refuse(near)) run.model->prepare(near);
  run.setup_prepare_ms = t0.elapsed_ms();
  t0.restart();
  run.model->prepare(setup.conditions);
  run.row.prepare_ms = t0.elapsed_ms();
  for (int k = 0; k < warmup_frames; ++k) renderer.render(setup, *run.model, run.image);
}

// The timed frames, interleaved: frame k of every model, then frame k + 1, so that load from
// elsewhere on the machine falls on all models alike.
void time_models(std::vector<ModelRun>& runs, const FrameSetup& setup, FrameRenderer& renderer, int frames,
                 const std::string& progress_prefix) {
  for (int k = 0; k < frames; ++k) {
    for (ModelRun& run : runs) {
      if (!run.ok()) continue;
      if (!progress_prefix.empty()) {
        std::fprintf(stderr, "\r\033[K%s: frame %d/%d %s", progress_prefix.c_str(), k + 1, frames, run.row.model.c_str());
        std::fflush(stderr);
      }
      const FrameTimes t = renderer.render(setup, *run.model, run.image);
      run.raycast_ms.push_back(t.raycast_ms);
      run.shade_ms.push_back(t.shade_ms);
      run.row.frame_ms.push_back(t.raycast_ms + t.shade_ms);
      run.row.nonfinite_pixels = t.nonfinite_pixels;
    }
  }
  for (ModelRun& run : runs) {
    if (!run.ok()) continue;
    run.row.frame_ms_median = median_of(run.row.frame_ms);
    run.row.raycast_ms_median = median_of(run.raycast_ms);
    run.row.shade_ms_median = median_of(run.shade_ms);
  }
}

// The display exposure of a scene (docs/bench.md, "Exposure"): the suite's fixed EV100, else the
// EV100 metered on the truth frame's median luminance, else (no truth) the renderer's default 13.
double scene_ev100(const BenchSuite& suite, const ModelRun* truth) {
  if (suite.exposure_ev100) return *suite.exposure_ev100;
  if (!truth) return 13.0;
  std::vector<double> y;
  y.reserve(truth->image.pixels.size());
  for (const Rgb& c : truth->image.pixels) y.push_back(luminance(c));
  return auto_exposure_ev100(median_of(std::move(y)));
}

// Ratios, errors against the truth, and the scene's files.
void measure_and_write(std::vector<ModelRun>& runs, const BenchScene& sc, const BenchSuite& suite, const DisplayEncoder& encoder,
                       const std::vector<HitKind>& kinds, const fs::path& scene_dir) {
  const ModelRun* truth = nullptr;
  const ModelRun* none = nullptr;
  for (const ModelRun& run : runs) {
    if (run.ok() && run.row.model == suite.truth) truth = &run;
    if (run.ok() && run.row.model == "none") none = &run;
  }
  const double ev100 = scene_ev100(suite, truth);
  const double exposure_scale = DisplayEncoder::exposure_scale_for_ev100(ev100);
  for (ModelRun& run : runs)
    if (run.ok()) encoder.encode(run.image, exposure_scale, run.rgb8);

  std::error_code ec;
  fs::create_directories(scene_dir, ec);
  if (ec) throw RunError(scene_dir.string() + ": cannot create the folder: " + ec.message());
  const int w = suite.width, h = suite.height;
  for (ModelRun& run : runs) {
    if (!run.ok()) continue;
    BenchRow& row = run.row;
    row.exposure_ev100 = ev100;
    if (none) row.ratio_to_none = row.frame_ms_median / none->row.frame_ms_median;
    const Metadata meta = {{"Software", std::string("skyrender ") + SKYRENDER_VERSION},
                           {"skyrender:model", row.model},
                           {"skyrender:model_identity", run.model->identity()},
                           {"skyrender:bench_scene", sc.name},
                           {"skyrender:exposure_ev100", static_cast<float>(ev100)}};
    write_exr((scene_dir / (row.model + ".exr")).string(), run.image, meta, "piz");
    write_png((scene_dir / (row.model + ".png")).string(), w, h, run.rgb8, meta, 1);
    if (!truth) continue;
    const FrameErrors e = compare_frames(run.image, run.rgb8, truth->image, truth->rgb8, kinds);
    row.has_errors = true;
    row.all = e.all, row.sky = e.sky, row.terrain = e.terrain;
    if (&run == truth) continue;
    write_png((scene_dir / (row.model + ".lum_err.png")).string(), w, h, false_colour(e.lum_rel_err, kLumErrScale), meta, 1);
    write_de2000_image((scene_dir / (row.model + ".de2000.png")).string(), w, h, e.de2000);
  }
}

// ---- bench.json -------------------------------------------------------------------------------

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

JsonObject stats_json(const ErrorStats& s) {
  JsonObject j;
  j.add("pixels", static_cast<long>(s.pixels)).add("lum_pixels", static_cast<long>(s.lum_pixels));
  j.add("lum_rel_err_median", s.lum_rel_err_median).add("lum_rel_err_p95", s.lum_rel_err_p95);
  j.add("de2000_mean", s.de2000_mean).add("de2000_p95", s.de2000_p95);
  return j;
}

std::string numbers_json(const std::vector<double>& v) {
  std::string s = "[";
  char buf[32];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.4f", i ? ", " : "", v[i]);
    s += buf;
  }
  return s + "]";
}

// JsonObject has no arrays: insert `"key": array_text` after the last member of an object's text.
void append_member(std::string& object_text, const std::string& key, const std::string& array_text) {
  object_text.insert(object_text.rfind('\n', object_text.rfind('}')), ",\n  " + json_escape(key) + ": " + array_text);
}

std::string indent_lines(const std::string& text, int spaces) {
  std::string out;
  const std::string pad(static_cast<std::size_t>(spaces), ' ');
  for (char c : text) out += c == '\n' ? "\n" + pad : std::string(1, c);
  return out;
}

std::string row_json(const ModelRun& run) {
  const BenchRow& row = run.row;
  JsonObject j;
  j.add("scene", row.scene).add("model", row.model).add("status", row.status);
  if (!row.note.empty()) j.add("note", row.note);
  j.add("width", row.width).add("height", row.height);
  j.add("frame_ms_median", row.frame_ms_median).add("raycast_ms_median", row.raycast_ms_median).add("shade_ms_median", row.shade_ms_median);
  j.add("prepare_ms", row.prepare_ms).add("setup_prepare_ms", run.setup_prepare_ms).add("ratio_to_none", row.ratio_to_none);
  j.add("exposure_ev100", row.exposure_ev100).add("nonfinite_pixels", static_cast<long>(row.nonfinite_pixels));
  if (row.has_errors) j.add("all", stats_json(row.all)).add("sky", stats_json(row.sky)).add("terrain", stats_json(row.terrain));
  std::string text = j.str(0);
  append_member(text, "frame_ms", numbers_json(row.frame_ms));
  return text;
}

}  // namespace

double auto_exposure_ev100(double median_luminance_cd_m2) {
  return std::log2(std::max(median_luminance_cd_m2, 1e-6) * 100.0 / 12.5);
}

BenchRunResult run_suite(const BenchSuite& suite, const BenchRunOptions& options) {
  const Stopwatch t_start;
  const std::string started_utc = utc_now();
  const fs::path dir(options.out_dir);

  // Once per suite: the terrain and its BVH, the display transform, the models, the lighting.
  const SuiteWorld world = build_world(suite);
  const DisplayEncoder encoder("", suite.display, suite.view);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw RunError(options.out_dir + ": cannot create the output folder: " + ec.message());
  ModelSet models(suite, options.progress);
  std::map<double, std::unique_ptr<Lighting>> lightings;
  JsonObject setup_json;
  setup_json.add("terrain_ms", world.terrain_ms).add("bvh_build_ms", world.bvh_ms);

  BenchRunResult result;
  std::vector<std::string> rows_json;
  for (std::size_t si = 0; si < suite.scenes.size(); ++si) {
    const BenchScene& sc = suite.scenes[si];
    std::unique_ptr<Lighting>& lighting = lightings[sc.turbidity];
    if (!lighting) {
      // The renderer's lighting of objects (core/render/sequence.cpp builds it the same way), the
      // same for every model, so that the comparison measures only what each does along the view.
      AtmosphereParameters p = suite.atmosphere;
      p.turbidity = sc.turbidity;
      const Stopwatch t0;
      lighting = std::make_unique<Lighting>(make_reference_lighting(p, models.cache_dir()));
      setup_json.add("lighting_ms_" + turbidity_key(sc.turbidity), t0.elapsed_ms());
    }
    const FrameSetup setup = scene_setup(suite, sc);
    FrameRenderer renderer(suite.width, suite.height, world.terrain.get(), world.tracer.get(), *lighting, suite.shadows,
                           Rgb(static_cast<float>(suite.atmosphere.ground_albedo)));
    std::vector<ModelRun> runs;
    for (const std::string& name : suite.models) {
      AtmosphereModel* model = models.get(name, sc.turbidity);
      if (!model) continue;
      ModelRun& run = runs.emplace_back();
      run.model = model;
      run.row.scene = sc.name, run.row.model = name, run.row.width = suite.width, run.row.height = suite.height;
      prepare_model(run, setup, renderer, suite.warmup_frames);
    }
    const std::string progress =
        options.progress ? "scene " + std::to_string(si + 1) + "/" + std::to_string(suite.scenes.size()) + " " + sc.name : "";
    time_models(runs, setup, renderer, suite.timed_frames, progress);
    // hit_kinds() is the last frame's; every model's frames cast the same rays.
    measure_and_write(runs, sc, suite, encoder, renderer.hit_kinds(), dir / sc.name);
    for (const ModelRun& run : runs) {
      result.truth_available = result.truth_available || (run.ok() && run.row.model == suite.truth);
      rows_json.push_back(row_json(run));
      result.rows.push_back(run.row);
    }
  }
  if (options.progress) std::fprintf(stderr, "\r\033[K");
  result.skipped = models.skipped();

  // bench.csv and bench.json.
  std::string csv = bench_csv_header() + "\n";
  for (const BenchRow& r : result.rows) csv += bench_csv_row(r) + "\n";
  write_file_atomically(dir / "bench.csv", csv);

  for (const auto& [key, ms] : models.build_ms()) setup_json.add(key, ms);
  JsonObject skipped;
  for (const BenchSkippedModel& s : result.skipped) skipped.add(s.model, s.reason);
  JsonObject head;
  head.add("skyrender_version", SKYRENDER_VERSION).add("suite", suite.source_file).add("started_utc", started_utc);
  head.add("width", suite.width).add("height", suite.height).add("warmup_frames", suite.warmup_frames).add("timed_frames", suite.timed_frames);
  head.add("threads", static_cast<int>(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
  head.add("hardware_threads", static_cast<int>(std::thread::hardware_concurrency()));
  head.add("truth", suite.truth).add("truth_available", result.truth_available);
  head.add("exposure", suite.exposure_ev100 ? "fixed EV100 for the suite" : "per scene: EV100 = log2(median truth luminance * 100 / 12.5)");
  head.add("frame_time", "ray cast + shade (FrameRenderer), median of the timed frames, models interleaved");
  head.add("setup", setup_json).add("skipped_models", skipped).add("wall_s", t_start.elapsed_s());
  std::string rows = "[";
  for (std::size_t i = 0; i < rows_json.size(); ++i) rows += (i ? ",\n    " : "\n    ") + indent_lines(rows_json[i], 4);
  rows += "\n  ]";
  std::string json = head.str(0);
  append_member(json, "rows", rows);
  write_file_atomically(dir / "bench.json", json + "\n");
  return result;
}

}  // namespace skyrender
