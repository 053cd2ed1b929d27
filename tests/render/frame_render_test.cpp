// End-to-end renders of tiny scenes: files, metadata, no NaN/Inf, aerial perspective that grows
// with distance, and bytes that do not depend on the thread count or the run.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>

#include <unistd.h>

#include <tbb/global_control.h>

#include "core/atmosphere/atmosphere.h"
#include "core/common/earth.h"
#include "core/common/error.h"
#include "core/config/scene_loader.h"
#include "core/output/image_writers.h"
#include "core/sky/model_registry.h"
#include "core/render/frame_renderer.h"
#include "core/render/sequence.h"
#include "core/scene/flight_path.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("skyrender_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kTinyScene = R"(
output: {width: 64, height: 36, formats: [exr, png]}
camera: {vertical_fov_deg: 50}
flight:
  fps: 2
  keyframes:
    - {time_s: 0, position_m: [0, -40000, 3500], heading_deg: 10, pitch_deg: -6}
    - {time_s: 1, position_m: [500, -39000, 3600], heading_deg: 20, pitch_deg: -5}
sun: {zenith_deg: 70, azimuth_deg: 40}
terrain:
  type: fbm
  fbm: {samples: 257, size_m: 100000, relief_m: 3000}
model: {name: hoffman-preetham}
)";

TEST(RenderSequence, WritesFramesLogsAndMetadataWithoutNonFinitePixels) {
  const fs::path dir = fresh_dir("e2e");
  const Scene scene = parse_scene(kTinyScene, "tiny.yaml");
  ASSERT_EQ(scene.frame_count(), 3);
  SequenceOptions o;
  o.out_dir = dir.string();
  const SequenceResult r = render_sequence(scene, o);
  EXPECT_EQ(r.frames_rendered, 3);
  EXPECT_EQ(r.nonfinite_pixels, 0u);
  for (int f = 0; f < 3; ++f) {
    ASSERT_TRUE(fs::exists(dir / frame_file_name(f, "exr"))) << f;
    ASSERT_TRUE(fs::exists(dir / frame_file_name(f, "png"))) << f;
    Metadata meta;
    const FrameImage img = read_image((dir / frame_file_name(f, "exr")).string(), &meta);
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 36);
    for (const Rgb& c : img.pixels) {
      ASSERT_TRUE(is_finite(c));
      ASSERT_GE(std::min({c.r, c.g, c.b}), 0.0f);
    }
    auto find = [&](const std::string& name) {
      for (const auto& m : meta)
        if (m.name == name) return std::get<std::string>(m.value);
      return std::string("(missing)");
    };
    EXPECT_EQ(find("skyrender:model"), "hoffman-preetham");
    EXPECT_EQ(find("skyrender:frame"), std::to_string(f));
    EXPECT_NE(find("skyrender:sun_zenith_deg"), "(missing)");
    EXPECT_NE(find("skyrender:camera_position_world_m"), "(missing)");
    // What the model honours of the atmosphere and what it ignores (its registry entry): Hoffman &
    // Preetham reads the amount, the ground albedo, H_R and g, not alpha, albedo or ozone.
    const std::string used = find("skyrender:atmosphere_used"), ignored = find("skyrender:atmosphere_ignored");
    EXPECT_NE(used.find("turbidity=3 aerosol_optical_depth_550=0.216"), std::string::npos) << used;
    EXPECT_NE(used.find("aerosol_g=0.8"), std::string::npos) << used;
    EXPECT_EQ(used.find("angstrom_alpha"), std::string::npos) << used;
    EXPECT_NE(ignored.find("angstrom_alpha=1.3 aerosol_single_scattering_albedo=0.9"), std::string::npos) << ignored;
    EXPECT_NE(ignored.find("ozone_column_du=300"), std::string::npos) << ignored;
    EXPECT_EQ(ignored.find("turbidity"), std::string::npos) << ignored;
  }
  // fps.csv: the header of the contract and one row per frame; run.json exists.
  std::istringstream csv(slurp(dir / "fps.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "frame,raycast_ms,shade_ms,write_ms,total_ms,fps");
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 3);
  const std::string run = slurp(dir / "run.json");
  EXPECT_NE(run.find("\"frames_rendered\": 3"), std::string::npos);
  EXPECT_NE(run.find("\"atmosphere_ignored\": \"angstrom_alpha=1.3"), std::string::npos) << run;
  // No temporary file is left behind.
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  fs::remove_all(dir);
}

TEST(RenderSequence, BytesDoNotDependOnThreadsOrRun) {
  const Scene scene = parse_scene(kTinyScene, "tiny.yaml");
  std::vector<fs::path> dirs;
  for (int threads : {1, 2, 2}) {
    const fs::path dir = fresh_dir("det" + std::to_string(dirs.size()));
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    SequenceOptions o;
    o.out_dir = dir.string();
    o.frames = std::make_pair(1, 2);
    render_sequence(scene, o);
    dirs.push_back(dir);
  }
  for (const char* ext : {"exr", "png"}) {
    const std::string a = slurp(dirs[0] / frame_file_name(1, ext));
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a, slurp(dirs[1] / frame_file_name(1, ext))) << ext << ": 1 vs 2 threads";
    EXPECT_EQ(slurp(dirs[1] / frame_file_name(1, ext)), slurp(dirs[2] / frame_file_name(1, ext))) << ext << ": two runs";
  }
  for (const auto& d : dirs) fs::remove_all(d);
}

TEST(RenderSequence, RefusesACameraBelowTheTerrain) {
  Scene scene = parse_scene(kTinyScene, "tiny.yaml");
  scene.flight.keyframes[0].position_m.z = 1.0;  // the fBm's lowest point is 30 m
  const fs::path dir = fresh_dir("below");
  SequenceOptions o;
  o.out_dir = dir.string();
  EXPECT_THROW(render_sequence(scene, o), InputError);
  EXPECT_FALSE(fs::exists(dir / frame_file_name(0, "exr")));
  fs::remove_all(dir);
}

// Aerial perspective: the farther the terrain, the closer its colour to the sky's in the same
// direction. Distances are binned in quartiles; the mean relative difference to the sky must fall
// from the nearest to the farthest quartile.
TEST(FrameRenderer, FartherTerrainIsCloserToTheSkyColour) {
  FbmSettings fbm;
  fbm.samples = 257;
  fbm.size_m = 100e3;
  const Heightfield terrain = make_fbm_heightfield(fbm);
  const auto tracer = TerrainTracer::create(terrain);
  const Atmosphere atmosphere{AtmosphereParameters{}};
  const Lighting lighting([&](double r, double mu) { return atmosphere.transmittance_to_top(r, mu); },
                          [](double, double) { return Spectrum(0.0); });
  FrameRenderer renderer(96, 54, &terrain, tracer.get(), lighting, true, Rgb(0.1f));
  ModelBuildOptions build;
  auto model = make_model("hoffman-preetham", build);
  FrameSetup setup;
  setup.pose = from_angles(earth::map_to_world(0, -45e3, 3500), 10.0, -4.0, 0.0);
  setup.vertical_fov_deg = 50;
  setup.sun_world = SunDirection{60.0, 200.0}.world();
  setup.conditions.observer_altitude_m = 3500;
  setup.conditions.sun_zenith_rad = 60.0 * 3.14159265358979 / 180.0;
  FrameImage image;
  renderer.render(setup, *model, image);
  const PinholeCamera cam(setup.pose, 50, 96, 54);
  const SunFrame frame = make_sun_frame(setup.pose.position_world, setup.sun_world);
  std::vector<std::pair<float, double>> d_and_diff;
  for (int y = 0; y < 54; ++y) {
    for (int x = 0; x < 96; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * 96 + x;
      if (renderer.hit_kinds()[p] == HitKind::kSky) continue;
      const Rgb sky = model->sky_radiance(frame.to_sun_frame(cam.direction(x + 0.5, y + 0.5)));
      d_and_diff.emplace_back(renderer.hit_distances_m()[p], std::abs(luminance(image.pixels[p]) - luminance(sky)) / luminance(sky));
    }
  }
  ASSERT_GT(d_and_diff.size(), 400u);
  std::sort(d_and_diff.begin(), d_and_diff.end());
  const std::size_t q = d_and_diff.size() / 4;
  auto mean = [&](std::size_t a, std::size_t b) {
    double s = 0;
    for (std::size_t i = a; i < b; ++i) s += d_and_diff[i].second;
    return s / static_cast<double>(b - a);
  };
  const double near = mean(0, q), far = mean(d_and_diff.size() - q, d_and_diff.size());
  EXPECT_GT(d_and_diff.back().first, 3.0f * d_and_diff.front().first);
  EXPECT_LT(far, near) << "near " << near << " far " << far;
}

}  // namespace
}  // namespace skyrender

namespace skyrender {
namespace {

// --resume re-renders a frame whose file was truncated under its final name (a copy, a full disk):
// a readable header is not enough, every pixel must decode.
TEST(RenderSequence, ResumeRerendersATruncatedFrame) {
  const fs::path dir = fresh_dir("resume_truncated");
  const Scene scene = parse_scene(kTinyScene, "tiny.yaml");
  SequenceOptions o;
  o.out_dir = dir.string();
  render_sequence(scene, o);
  const fs::path frame = dir / frame_file_name(1, "exr");
  const std::string complete = slurp(frame);
  { std::ofstream(frame, std::ios::binary | std::ios::trunc) << complete.substr(0, complete.size() / 2); }
  o.resume = true;
  const SequenceResult r = render_sequence(scene, o);
  EXPECT_EQ(r.frames_rendered, 1);
  EXPECT_EQ(r.frames_skipped, 2);
  EXPECT_EQ(slurp(frame), complete);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skyrender

namespace skyrender {
namespace {

// The AOV layers (FrameAovs) of one frame that sees the three kinds of hit: from 10 km south of the
// 100 km terrain patch, the steep rays meet the ground sphere before the patch, the shallow ones
// the terrain, the upper ones the sky.
struct AovFrame {
  FbmSettings fbm;
  Heightfield terrain;
  std::unique_ptr<TerrainTracer> tracer;
  Atmosphere atmosphere{AtmosphereParameters{}};
  Lighting lighting;
  FrameSetup setup;
  AovFrame()
      : fbm([] {
          FbmSettings f;
          f.samples = 129;
          f.size_m = 100e3;
          return f;
        }()),
        terrain(make_fbm_heightfield(fbm)),
        tracer(TerrainTracer::create(terrain)),
        lighting([this](double r, double mu) { return atmosphere.transmittance_to_top(r, mu); },
                 [](double, double) { return Spectrum(0.0); }) {
    setup.pose = from_angles(earth::map_to_world(0, -60e3, 3500), 0.0, -4.0, 0.0);
    setup.vertical_fov_deg = 50;
    setup.sun_world = SunDirection{60.0, 200.0}.world();
    setup.conditions.observer_altitude_m = 3500;
    setup.conditions.sun_zenith_rad = 60.0 * 3.14159265358979 / 180.0;
  }
};

class AovLayers : public testing::TestWithParam<const char*> {};

TEST_P(AovLayers, HoldTheBeautysTermsDepthAndHitKind) {
  AovFrame f;
  constexpr int kW = 64, kH = 36;
  FrameRenderer renderer(kW, kH, &f.terrain, f.tracer.get(), f.lighting, true, Rgb(0.1f));
  ModelBuildOptions build;
  auto model = make_model(GetParam(), build);

  FrameImage plain;
  renderer.render(f.setup, *model, plain);
  EXPECT_FALSE(plain.aovs.any()) << "layers allocated without being asked for";

  FrameImage image(kW, kH);
  image.allocate_aovs(true, true, true, true, true);
  const FrameTimes times = renderer.render(f.setup, *model, image);
  EXPECT_EQ(times.nonfinite_pixels, 0u);
  // The layers change nothing of the beauty.
  ASSERT_EQ(image.pixels.size(), plain.pixels.size());
  for (std::size_t p = 0; p < plain.pixels.size(); ++p) ASSERT_TRUE(image.pixels[p] == plain.pixels[p]) << p;

  const FrameAovs& a = image.aovs;
  const std::size_t n = static_cast<std::size_t>(kW) * kH;
  ASSERT_EQ(a.depth_m.size(), n);
  ASSERT_EQ(a.hit.size(), n);
  int count[3] = {0, 0, 0};
  float max_haze = 0.0f;  // 1 - transmittance (green) over the objects
  int lit = 0;            // objects with a radiance of their own (the others are in shadow)
  for (std::size_t p = 0; p < n; ++p) {
    const HitKind kind = renderer.hit_kinds()[p];
    ++count[static_cast<int>(kind)];
    EXPECT_EQ(a.hit[p], static_cast<std::uint8_t>(kind)) << p;
    const Rgb sum = a.object[p] * a.transmittance[p] + a.inscatter[p];
    for (int c = 0; c < 3; ++c) {
      const float b = c == 0 ? image.pixels[p].r : (c == 1 ? image.pixels[p].g : image.pixels[p].b);
      const float s = c == 0 ? sum.r : (c == 1 ? sum.g : sum.b);
      ASSERT_NEAR(s, b, 1e-6f * std::abs(b) + 1e-30f) << "pixel " << p << " channel " << c;
    }
    if (kind == HitKind::kSky) {
      EXPECT_EQ(a.depth_m[p], std::numeric_limits<float>::infinity()) << p;
      EXPECT_TRUE(a.object[p] == Rgb(0.0f) && a.transmittance[p] == Rgb(0.0f)) << p;
      EXPECT_TRUE(a.inscatter[p] == image.pixels[p]) << p;
    } else {
      EXPECT_EQ(a.depth_m[p], renderer.hit_distances_m()[p]) << p;
      EXPECT_GT(a.depth_m[p], 0.0f) << p;
      EXPECT_TRUE(is_finite(a.object[p]) && is_finite(a.transmittance[p]) && is_finite(a.inscatter[p])) << p;
      if (luminance(a.object[p]) > 0.0f) ++lit;
      EXPECT_GE(a.transmittance[p].g, 0.0f);
      EXPECT_LE(a.transmittance[p].g, 1.0f);
      max_haze = std::max(max_haze, 1.0f - a.transmittance[p].g);
    }
  }
  EXPECT_GT(count[0], 50);
  EXPECT_GT(count[1], 50) << "no terrain in the frame";
  EXPECT_GT(count[2], 50) << "no ground sphere in the frame";
  EXPECT_GT(lit, 100) << "the object layer is black";
  if (std::string(GetParam()) == "none") {
    EXPECT_EQ(max_haze, 0.0f) << "no atmosphere: transmittance 1";
  } else {
    EXPECT_GT(max_haze, 0.05f) << "tens of kilometres of air must dim the terrain";
  }
}

INSTANTIATE_TEST_SUITE_P(Models, AovLayers, testing::Values("none", "hoffman-preetham", "thesis"),
                         [](const testing::TestParamInfo<const char*>& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

TEST(AovLayers, OnlyTheLayersAskedForAreAllocatedAndFilled) {
  AovFrame f;
  FrameRenderer renderer(64, 36, &f.terrain, f.tracer.get(), f.lighting, true, Rgb(0.1f));
  ModelBuildOptions build;
  auto model = make_model("hoffman-preetham", build);
  FrameImage image(64, 36);
  image.allocate_aovs(true, false, false, false, true);
  renderer.render(f.setup, *model, image);
  EXPECT_EQ(image.aovs.depth_m.size(), 64u * 36u);
  EXPECT_EQ(image.aovs.hit.size(), 64u * 36u);
  EXPECT_TRUE(image.aovs.transmittance.empty());
  EXPECT_TRUE(image.aovs.inscatter.empty());
  EXPECT_TRUE(image.aovs.object.empty());
  EXPECT_EQ(image.aovs.hit, std::vector<std::uint8_t>(reinterpret_cast<const std::uint8_t*>(renderer.hit_kinds().data()),
                                                      reinterpret_cast<const std::uint8_t*>(renderer.hit_kinds().data()) + 64 * 36));
}

// The layers' bytes in the file do not depend on the thread count either.
TEST(RenderSequence, AovBytesDoNotDependOnThreads) {
  Scene scene = parse_scene(kTinyScene, "tiny.yaml");
  scene.output.aovs = AovSet{true, true, true, true, true};
  scene.output.write_png = false;
  std::vector<fs::path> dirs;
  for (int threads : {1, 2}) {
    const fs::path dir = fresh_dir("aovdet" + std::to_string(threads));
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    SequenceOptions o;
    o.out_dir = dir.string();
    o.frames = std::make_pair(1, 2);
    render_sequence(scene, o);
    dirs.push_back(dir);
  }
  const std::string a = slurp(dirs[0] / frame_file_name(1, "exr"));
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, slurp(dirs[1] / frame_file_name(1, "exr")));
  for (const auto& d : dirs) fs::remove_all(d);
}

}  // namespace
}  // namespace skyrender
