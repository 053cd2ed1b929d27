#include "core/bake/bake_config.h"

#include <cmath>
#include <set>

#include <yaml-cpp/yaml.h>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace skyrender {
namespace {

[[noreturn]] void fail(const std::string& file, const YAML::Mark& m, const std::string& key, const std::string& what) {
  std::string where = file;
  if (m.line >= 0) where += ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  throw InputError(where + ": " + key + ": " + what);
}

std::vector<double> increasing_list(const YAML::Node& root, const std::string& file, const char* key, double lo,
                                    double hi, std::size_t min_size) {
  const YAML::Node n = root[key];
  if (!n) fail(file, root.Mark(), key, "missing (expected a list of numbers)");
  if (!n.IsSequence()) fail(file, n.Mark(), key, "expected a list of numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double x = 0.0;
    try {
      x = n[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(file, n[i].Mark(), std::string(key) + "[" + std::to_string(i) + "]", "expected a number");
    }
    if (!std::isfinite(x) || x < lo || x > hi)
      fail(file, n[i].Mark(), std::string(key) + "[" + std::to_string(i) + "]",
           "expected a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    if (!v.empty() && !(x > v.back()))
      fail(file, n[i].Mark(), std::string(key) + "[" + std::to_string(i) + "]", "the list must be strictly increasing");
    v.push_back(x);
  }
  if (v.size() < min_size || v.size() > 1024)
    fail(file, n.Mark(), key, "expected " + std::to_string(min_size) + " to 1024 values");
  return v;
}

std::string word(const YAML::Node& root, const std::string& file, const char* key, const std::string& fallback,
                 const std::set<std::string>& allowed) {
  const YAML::Node n = root[key];
  if (!n) return fallback;
  std::string s;
  try {
    s = n.as<std::string>();
  } catch (const YAML::Exception&) {
    fail(file, n.Mark(), key, "expected a word");
  }
  if (!allowed.count(s)) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    fail(file, n.Mark(), key, "unknown value \"" + s + "\" (expected one of " + list + ")");
  }
  return s;
}

}  // namespace

BakeConfig parse_bake_config(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    fail(file, e.mark, "(document)", e.msg);
  }
  if (!root.IsMap()) fail(file, root.Mark(), "(document)", "expected a map of bake settings");
  static const std::set<std::string> known = {"layers_km", "turbidities", "sun_zeniths_deg", "directions",
                                              "horizon_mapping", "source", "synthetic_noise"};
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (!known.count(k)) fail(file, kv.first.Mark(), k, "unknown key");
  }
  BakeConfig c;
  for (double km : increasing_list(root, file, "layers_km", 0.0, 30.0, 1)) c.grid.layer_altitudes_m.push_back(km * 1000.0);
  c.grid.turbidities = increasing_list(root, file, "turbidities", 1.0, 20.0, 2);
  c.grid.sun_zeniths_deg = increasing_list(root, file, "sun_zeniths_deg", 0.0, 96.0, 2);
  c.directions = word(root, file, "directions", "dense", {"thesis271", "dense"}) == "dense" ? DirectionSet::kDense
                                                                                            : DirectionSet::kThesis271;
  c.horizon_mapping = word(root, file, "horizon_mapping", "remapped-zenith", {"remapped-zenith", "cosine-offset"}) ==
                              "remapped-zenith"
                          ? HorizonMapping::kRemappedZenith
                          : HorizonMapping::kCosineOffset;
  c.source = word(root, file, "source", "reference", {"reference", "synthetic"}) == "reference" ? SkySourceKind::kReference
                                                                                               : SkySourceKind::kSynthetic;
  if (const YAML::Node n = root["synthetic_noise"]) {
    try {
      c.synthetic_noise = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(file, n.Mark(), "synthetic_noise", "expected a number");
    }
    if (!(c.synthetic_noise >= 0.0 && c.synthetic_noise <= 0.5)) fail(file, n.Mark(), "synthetic_noise", "expected 0 to 0.5");
  }
  return c;
}

std::string_view default_bake_config_yaml() {
  static constexpr const char* kYaml =
#include "default_bake_config.inc"
      ;
  return kYaml;
}

BakeConfig load_bake_config(const std::filesystem::path& path) { return parse_bake_config(read_file(path), path.string()); }

}  // namespace skyrender
