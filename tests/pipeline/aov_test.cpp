// EXR AOV layers (`render --aovs`, scene key output.aovs; docs/pipeline.md): the real executable's
// files read back with OpenImageIO. The channel names are OpenEXR's layer names; beauty = object *
// transmittance + inscatter on every pixel within half precision; Z is the renderer's hit distance
// in float32 (+inf exactly for sky) and hit its hit kind, compared with a FrameRenderer's ray cast
// of the same frame; without --aovs the file holds R,G,B alone and the same beauty.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/atmosphere/atmosphere.h"
#include "core/common/earth.h"
#include "core/scene/camera.h"
#include "core/config/scene_loader.h"
#include "core/render/frame_plan.h"
#include "core/render/frame_renderer.h"
#include "core/scene/flight_path.h"
#include "raytrace/terrain_tracer.h"
#include "tests/pipeline/pipeline_test_support.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;
using namespace pipeline_test;

// 10 km south of a 100 km terrain patch, looking north and a little down: the steep rays meet the
// ground sphere before the patch, the shallow ones the terrain, the upper ones the sky.
const char* kScene = R"(output: {width: 64, height: 36, formats: [exr]}
camera: {vertical_fov_deg: 50}
flight:
  keyframes:
    - {time_s: 0, position_m: [0, -60000, 3500], heading_deg: 0, pitch_deg: -4}
sun: {zenith_deg: 60, azimuth_deg: 200}
terrain: {fbm: {samples: 129, size_m: 100000}}
)";

struct Exr {
  OIIO::ImageSpec spec;
  std::vector<float> values;  // every channel, interleaved
  float at(std::size_t pixel, const std::string& channel) const {
    const int c = spec.channelindex(channel);
    EXPECT_GE(c, 0) << channel;
    return values[pixel * spec.nchannels + c];
  }
};

Exr read_exr(const fs::path& file) {
  Exr e;
  auto in = OIIO::ImageInput::open(file.string());
  EXPECT_TRUE(in) << file << ": " << OIIO::geterror();
  if (!in) return e;
  e.spec = in->spec();
  e.values.resize(static_cast<std::size_t>(e.spec.width) * e.spec.height * e.spec.nchannels);
  EXPECT_TRUE(in->read_image(0, 0, 0, e.spec.nchannels, OIIO::TypeDesc::FLOAT, e.values.data()));
  in->close();
  return e;
}

std::set<std::string> channel_names(const OIIO::ImageSpec& spec) { return {spec.channelnames.begin(), spec.channelnames.end()}; }

// The frame's ray cast as the render does it (core/render/sequence.cpp): kinds and distances.
struct Cast {
  std::vector<HitKind> kinds;
  std::vector<float> distances_m;
};
Cast cast_frame(const std::string& scene_file) {
  const Scene scene = load_scene(scene_file);
  const FlightPath flight(scene.flight, scene.sun);
  const double t = scene.frame_time_s(0);
  const FrameSetup setup = make_frame_setup(flight.pose(t), scene.camera.vertical_fov_deg, flight.sun(t));
  const Heightfield terrain = make_fbm_heightfield(scene.terrain.fbm);
  const auto tracer = TerrainTracer::create(terrain);
  const Lighting lighting([](double, double) { return Spectrum(1.0); }, [](double, double) { return Spectrum(0.0); });
  FrameRenderer renderer(scene.output.width, scene.output.height, &terrain, tracer.get(), lighting, scene.terrain.shadows,
                         Rgb(static_cast<float>(scene.atmosphere.ground_albedo)));
  renderer.cast(setup);
  return {renderer.hit_kinds(), renderer.hit_distances_m()};
}

const std::set<std::string> kAllChannels = {"R", "G", "B", "Z", "transmittance.R", "transmittance.G", "transmittance.B",
                                            "inscatter.R", "inscatter.G", "inscatter.B", "object.R", "object.G", "object.B", "hit"};

class AovFile : public testing::TestWithParam<const char*> {};

TEST_P(AovFile, LayersComposeToTheBeautyWithTheRenderersDepthAndHits) {
  TempDir dir(std::string("aov_") + GetParam());
  const std::string scene = dir / "scene.yaml";
  write_text(scene, kScene);
  const std::vector<std::string> env = {"XDG_CACHE_HOME=" + shared_cache_dir()};
  const CommandResult r = run_skyrender({"render", scene, "--out", dir / "aov", "--model", GetParam(), "--aovs",
                                         "depth,transmittance,inscatter,object,hit"}, env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CommandResult plain = run_skyrender({"render", scene, "--out", dir / "plain", "--model", GetParam()}, env);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;

  const Exr e = read_exr(fs::path(dir / "aov") / "frame_00000.exr");
  ASSERT_EQ(e.spec.width, 64);
  EXPECT_EQ(channel_names(e.spec), kAllChannels);
  EXPECT_EQ(e.spec.nchannels, 14);
  // Z in float32 (half stops at 65504 m), the others in half like the beauty.
  for (int c = 0; c < e.spec.nchannels; ++c)
    EXPECT_EQ(e.spec.channelformat(c), e.spec.channelnames[c] == "Z" ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::HALF) << e.spec.channelnames[c];

  // Without --aovs: exactly R,G,B, and the same beauty.
  const Exr p = read_exr(fs::path(dir / "plain") / "frame_00000.exr");
  EXPECT_EQ(p.spec.channelnames, (std::vector<std::string>{"R", "G", "B"}));

  const Cast cast = cast_frame(scene);
  const std::size_t n = 64 * 36;
  ASSERT_EQ(cast.kinds.size(), n);
  int count[3] = {0, 0, 0};
  float max_haze = 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    for (const char* c : {"R", "G", "B"}) {
      const float beauty = e.at(i, c);
      ASSERT_EQ(beauty, p.at(i, c)) << "pixel " << i << " " << c << ": the layers changed the beauty";
      const float o = e.at(i, std::string("object.") + c), t = e.at(i, std::string("transmittance.") + c),
                  s = e.at(i, std::string("inscatter.") + c);
      ASSERT_TRUE(std::isfinite(beauty) && std::isfinite(o) && std::isfinite(t) && std::isfinite(s)) << i;
      ASSERT_GE(std::min({beauty, o, t, s}), 0.0f) << i;
      // Each of the four values rounded to half (11 significant bits: 2^-11 relative) once.
      ASSERT_NEAR(o * t + s, beauty, 1.5e-3f * (beauty + o * t + s) + 1e-7f) << "pixel " << i << " " << c;
      if (std::string(c) == "G" && cast.kinds[i] != HitKind::kSky) max_haze = std::max(max_haze, 1.0f - t);
    }
    const float hit = e.at(i, "hit"), z = e.at(i, "Z");
    ASSERT_TRUE(hit == 0.0f || hit == 1.0f || hit == 2.0f) << i << ": " << hit;
    EXPECT_EQ(hit, static_cast<float>(cast.kinds[i])) << i;
    ++count[static_cast<int>(hit)];
    if (cast.kinds[i] == HitKind::kSky) {
      EXPECT_EQ(z, std::numeric_limits<float>::infinity()) << i;
      EXPECT_EQ(e.at(i, "object.G"), 0.0f) << i;
      EXPECT_EQ(e.at(i, "transmittance.G"), 0.0f) << i;
      EXPECT_EQ(e.at(i, "inscatter.G"), e.at(i, "G")) << i;
    } else {
      EXPECT_EQ(z, cast.distances_m[i]) << i;
      EXPECT_TRUE(std::isfinite(z) && z > 0.0f) << i;
    }
  }
  EXPECT_GT(count[0], 50);
  EXPECT_GT(count[1], 50) << "no terrain in the frame";
  EXPECT_GT(count[2], 50) << "no ground sphere in the frame";
  if (std::string(GetParam()) == "none") EXPECT_EQ(max_haze, 0.0f) << "no atmosphere: transmittance 1";
  else EXPECT_GT(max_haze, 0.05f) << "tens of kilometres of air must dim the terrain";
}

INSTANTIATE_TEST_SUITE_P(Models, AovFile, testing::Values("none", "hoffman-preetham", "thesis", "reference"), [](const testing::TestParamInfo<const char*>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
});

// Without terrain, looking down: every pixel meets the ground sphere, and Z is the analytic
// distance along the pixel's ray to it (the renderer's directions are float: 1e-4 relative).
TEST(AovFile, DepthIsTheDistanceToTheGroundSphere) {
  TempDir dir("aov_sphere");
  const std::string scene = dir / "scene.yaml";
  write_text(scene, R"(output: {width: 64, height: 36, formats: [exr]}
camera: {vertical_fov_deg: 40}
flight:
  keyframes:
    - {time_s: 0, position_m: [0, 0, 2000], heading_deg: 30, pitch_deg: -35}
terrain: {type: none}
)");
  const CommandResult r = run_skyrender({"render", scene, "--out", dir / "out", "--model", "none", "--aovs", "depth,hit"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Exr e = read_exr(fs::path(dir / "out") / "frame_00000.exr");
  EXPECT_EQ(channel_names(e.spec), (std::set<std::string>{"R", "G", "B", "Z", "hit"}));
  const Scene s = load_scene(scene);
  const FlightPath flight(s.flight, s.sun);
  const PinholeCamera camera(flight.pose(0.0), s.camera.vertical_fov_deg, 64, 36);
  const glm::dvec3 origin = camera.pose().position_world;
  const double r_m = glm::length(origin - earth::centre());
  double max_rel = 0.0;
  for (int y = 0; y < 36; ++y) {
    for (int x = 0; x < 64; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * 64 + x;
      const glm::dvec3 d = camera.direction(x + 0.5, y + 0.5);
      const double expected_m = earth::distance_to_ground_m(r_m, glm::dot(d, earth::up(origin)));
      ASSERT_GT(expected_m, 2000.0) << i;
      EXPECT_EQ(e.at(i, "hit"), 2.0f) << i;
      max_rel = std::max(max_rel, std::abs(e.at(i, "Z") - expected_m) / expected_m);
    }
  }
  EXPECT_LT(max_rel, 1e-4);
}

TEST(AovFile, AllIsEveryLayerAndTheSceneKeyAsksLikeTheOption) {
  TempDir dir("aov_all");
  const std::string scene = dir / "scene.yaml";
  write_text(scene, kScene);
  const CommandResult all = run_skyrender({"render", scene, "--out", dir / "all", "--model", "none", "--aovs", "all"});
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_EQ(channel_names(read_exr(fs::path(dir / "all") / "frame_00000.exr").spec), kAllChannels);

  // The scene key; the option overrides it (none: the beauty alone).
  std::string with_key = kScene;
  with_key.replace(with_key.find("formats: [exr]"), 14, "formats: [exr], aovs: [hit, depth]");
  const std::string keyed = dir / "keyed.yaml";
  write_text(keyed, with_key);
  ASSERT_EQ(run_skyrender({"render", keyed, "--out", dir / "key", "--model", "none"}).exit_code, 0);
  EXPECT_EQ(channel_names(read_exr(fs::path(dir / "key") / "frame_00000.exr").spec), (std::set<std::string>{"R", "G", "B", "Z", "hit"}));
  ASSERT_EQ(run_skyrender({"render", keyed, "--out", dir / "over", "--model", "none", "--aovs", "none"}).exit_code, 0);
  EXPECT_EQ(read_exr(fs::path(dir / "over") / "frame_00000.exr").spec.channelnames, (std::vector<std::string>{"R", "G", "B"}));
  // --resume re-renders a frame whose layers are not the ones asked for now.
  const CommandResult resumed = run_skyrender({"render", keyed, "--out", dir / "over", "--model", "none", "--resume"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(channel_names(read_exr(fs::path(dir / "over") / "frame_00000.exr").spec), (std::set<std::string>{"R", "G", "B", "Z", "hit"}));
}

}  // namespace
}  // namespace skyrender
