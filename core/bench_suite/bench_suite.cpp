#include "core/bench_suite/bench_suite.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/text.h"
#include "core/config/atmosphere_block.h"
#include "core/config/yaml_reader.h"
#include "core/scene/limits.h"
#include "core/sky/model_registry.h"

namespace skyrender {
namespace {

bool valid_scene_name(const std::string& s) {
  if (s.empty() || s.size() > 100 || s[0] == '.') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
  });
}

double wrap_degrees(double a) {
  a = std::fmod(a, 360.0);
  return a < 0.0 ? a + 360.0 : a;
}

// `atmosphere` is the suite's (its amount is the default of a scene that gives none).
BenchScene read_scene(YamlMap m, const YAML::Node& node, const AtmosphereParameters& atmosphere) {
  BenchScene s;
  s.turbidity = atmosphere.turbidity;
  s.line = node.Mark().line + 1;
  s.column = node.Mark().column + 1;
  const YAML::Node name_node = m.node("name");
  s.name = m.string("name", "");
  if (!valid_scene_name(s.name))
    m.fail_at(name_node, "name", "expected a scene name of letters, digits, '.', '_', '-' (it names a folder), found '" + s.name + "'");
  s.x_m = m.number("x_m", s.x_m, -1e6, 1e6);
  s.y_m = m.number("y_m", s.y_m, -1e6, 1e6);
  // At least 1 m rather than the scene's 0: a bench camera stands still, and one on the ground
  // sphere would see half its frame as ground.
  s.altitude_m = m.number("altitude_m", s.altitude_m, 1.0, kMaxAltitude_m);
  s.pitch_deg = m.number("pitch_deg", s.pitch_deg, -89.0, 89.0);
  s.sun_zenith_deg = m.number("sun_zenith_deg", s.sun_zenith_deg, kMinSunZenith_deg, kMaxSunZenith_deg);
  s.sun_azimuth_deg = m.number("sun_azimuth_deg", s.sun_azimuth_deg, -360.0, 720.0);
  s.turbidity = read_aerosol_amount(m, atmosphere, s.turbidity);
  const bool has_look = m.has("look"), has_heading = m.has("heading_deg");
  if (has_look == has_heading)
    m.fail_at(has_look ? m.node("look") : node, "look", "give exactly one of look (toward-sun, away-from-sun) or heading_deg");
  if (has_look) {
    const std::string look = m.choice("look", "toward-sun", {"toward-sun", "away-from-sun"});
    s.heading_deg = wrap_degrees(s.sun_azimuth_deg + (look == "toward-sun" ? 0.0 : 180.0));
  } else {
    s.heading_deg = m.number("heading_deg", 0.0, -360.0, 720.0);
  }
  m.finish();
  return s;
}

BenchSuite parse_suite_document(const std::string& yaml_text, const std::string& file) {
  const YAML::Node root = load_one_document(yaml_text, file);
  if (!root || root.IsNull()) throw InputError(file + ": the suite is empty; expected a mapping (see configs/bench/suite.yaml)");

  BenchSuite s;
  s.source_file = file;
  YamlMap top(root, "", file);
  // Narrower than a scene's frame on purpose: every model renders each bench frame many times
  // (warm-up, timed, the truth), so a side is at most 8192 (8192x8192 is kMaxFramePixels), and at
  // least 8 so that a frame holds whole 4x4 ray packets and error percentiles mean something.
  s.width = top.integer("width", s.width, 8, 8192);
  s.height = top.integer("height", s.height, 8, 8192);
  static_assert(8192L * 8192L <= kMaxFramePixels, "a bench frame must be a frame the renderer accepts");
  s.warmup_frames = top.integer("warmup_frames", s.warmup_frames, 1, 100);
  s.timed_frames = top.integer("timed_frames", s.timed_frames, 5, 1000);
  s.vertical_fov_deg = top.number("vertical_fov_deg", s.vertical_fov_deg, 1.0, 170.0);
  s.shadows = top.boolean("shadows", s.shadows);
  s.cache_dir = top.string("cache_dir", s.cache_dir);

  // Models: the contract's names, each once.
  if (top.has("models")) {
    const YAML::Node n = top.node("models");
    if (!n.IsSequence() || n.size() == 0) top.fail_at(n, "models", "expected a non-empty list of model names");
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string path = "models[" + std::to_string(i) + "]";
      const std::string name = n[i].IsScalar() ? n[i].Scalar() : "";
      // A name of the contract that this build lacks is kept (the runner skips it with its
      // reason); an unknown one is refused here, with the nearest name.
      try {
        find_model(name);
      } catch (const InputError& e) {
        if (std::string(e.what()).rfind("unknown model", 0) == 0) yaml_fail(file, n[i].Mark(), path, e.what());
      }
      if (std::find(s.models.begin(), s.models.end(), name) != s.models.end()) yaml_fail(file, n[i].Mark(), path, "model '" + name + "' listed twice");
      s.models.push_back(name);
    }
  } else {
    s.models = available_model_names();
  }
  const YAML::Node truth_node = top.node("truth");
  s.truth = top.string("truth", s.truth);
  if (std::find(s.models.begin(), s.models.end(), s.truth) == s.models.end())
    top.fail_at(truth_node, "truth", "the truth model '" + s.truth + "' is not one of the suite's models");

  // Exposure: "auto" (per scene, from the truth) or a fixed EV100 for the whole suite.
  if (top.has("exposure_ev100")) {
    const YAML::Node n = top.node("exposure_ev100");
    if (!(n.IsScalar() && n.Scalar() == "auto")) s.exposure_ev100 = yaml_number(n, file, "exposure_ev100", -10.0, 30.0);
  }
  {
    YamlMap c = top.map("colour");
    s.display = c.string("display", s.display);
    s.view = c.string("view", s.view);
    c.finish();
  }
  {
    YamlMap t = top.map("terrain");
    s.terrain.seed = static_cast<std::uint64_t>(t.integer("seed", static_cast<int>(s.terrain.seed), 0, 2147483647));
    s.terrain.size_m = t.number("size_m", s.terrain.size_m, 100.0, 2e6);
    s.terrain.samples = t.integer("samples", s.terrain.samples, 3, 8193);
    s.terrain.relief_m = t.number("relief_m", s.terrain.relief_m, 0.0, 20000.0);
    t.finish();
  }
  {
    read_atmosphere_block(top.map("atmosphere"), s.atmosphere);
  }

  const YAML::Node scenes = top.node("scenes");
  if (!scenes || !scenes.IsSequence() || scenes.size() == 0)
    top.fail_at(scenes, "scenes", "expected a non-empty list of scenes {name, altitude_m, sun_zenith_deg, ...}");
  std::set<std::string> names;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string path = "scenes[" + std::to_string(i) + "]";
    BenchScene sc = read_scene(YamlMap(scenes[i], path, file), scenes[i], s.atmosphere);
    if (!names.insert(sc.name).second) yaml_fail(file, scenes[i]["name"].Mark(), path + ".name", "scene name '" + sc.name + "' used twice");
    s.scenes.push_back(sc);
  }
  top.finish();
  return s;
}

}  // namespace

BenchSuite parse_suite(const std::string& yaml_text, const std::string& file) {
  try {
    return parse_suite_document(yaml_text, file);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's own conversions (a mapping used as a key, ...) are bad input too, at their mark.
    yaml_fail(file, e.mark, "(structure)", e.msg);
  }
}

BenchSuite load_suite(const std::string& file) {
  std::string text;
  try {
    text = read_file(file);
  } catch (const InputError&) {
    throw InputError(file + ": cannot read the suite file (does it exist?)");
  }
  return parse_suite(text, file);
}

std::string suite_location(const BenchSuite& suite, const BenchScene& scene) {
  return suite.source_file + ":" + std::to_string(scene.line) + ":" + std::to_string(scene.column) + ": scenes[" + scene.name + "]";
}

}  // namespace skyrender
