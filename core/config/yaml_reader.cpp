#include "core/config/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/common/error.h"
#include "core/common/text.h"

namespace skyrender {
namespace {

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    default: return "an undefined value";
  }
}

}  // namespace

void yaml_fail(const std::string& file, const YAML::Mark& mark, const std::string& key_path, const std::string& what) {
  std::ostringstream s;
  s << file;
  if (mark.line >= 0) s << ":" << mark.line + 1 << ":" << mark.column + 1;
  s << ": " << key_path << ": " << what;
  throw InputError(s.str());
}

YAML::Node load_one_document(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    yaml_fail(file, e.mark, "(syntax)", e.msg);
  }
  std::istringstream lines(yaml_text);
  std::string line;
  bool content = false;
  for (int n = 1; std::getline(lines, line); ++n) {
    const bool marker = line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0;
    if (marker && content)
      throw InputError(file + ":" + std::to_string(n) + ":1: (syntax): expected one YAML document, found a second ('" + line.substr(0, 3) + "')");
    if (!marker && !line.empty() && line[0] != '#') content = true;
  }
  return root;
}

double yaml_number(const YAML::Node& n, const std::string& file, const std::string& key_path, double min, double max) {
  if (!n.IsScalar()) yaml_fail(file, n.Mark(), key_path, "expected a number, found " + describe(n));
  double v = 0.0;
  // yaml-cpp accepts .nan/.inf; a scene value must be a finite number.
  const std::string& text = n.Scalar();
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    yaml_fail(file, n.Mark(), key_path, "expected a number, found '" + text + "'");
  }
  if (!std::isfinite(v)) yaml_fail(file, n.Mark(), key_path, "expected a finite number, found '" + text + "'");
  if (v < min || v > max)
    yaml_fail(file, n.Mark(), key_path,
              "expected a number in [" + format_number(min) + ", " + format_number(max) + "], found " + text);
  return v;
}

YamlMap::YamlMap(const YAML::Node& node, std::string path, const std::string& file)
    : node_(node), path_(std::move(path)), file_(file) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    yaml_fail(file_, node_.Mark(), path_.empty() ? "(top level)" : path_, "expected a mapping of keys, found " + describe(node_));
  if (node_ && node_.IsMap()) {
    std::map<std::string, int> seen;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (!it->first.IsScalar())
        yaml_fail(file_, it->first.Mark(), path_.empty() ? "(top level)" : path_, "expected a key name, found " + describe(it->first));
      const std::string k = it->first.Scalar();
      if (++seen[k] > 1) yaml_fail(file_, it->first.Mark(), key_path(k), "duplicate key");
    }
  }
}

bool YamlMap::has(const std::string& key) {
  consumed_.insert(key);
  return node_ && node_.IsMap() && node_[key];
}

YAML::Node YamlMap::node(const std::string& key) {
  consumed_.insert(key);
  if (!has(key)) return YAML::Node();
  return node_[key];
}

YamlMap YamlMap::map(const std::string& key) { return YamlMap(node(key), key_path(key), file_); }

void YamlMap::fail_at(const YAML::Node& n, const std::string& key, const std::string& what) const {
  yaml_fail(file_, n ? n.Mark() : (node_ ? node_.Mark() : YAML::Mark::null_mark()), key_path(key), what);
}

double YamlMap::number(const std::string& key, double fallback, double min, double max) {
  consumed_.insert(key);  // known even when absent, for "did you mean"
  if (!has(key)) return fallback;
  return yaml_number(node(key), file_, key_path(key), min, max);
}

int YamlMap::integer(const std::string& key, int fallback, long min, long max) {
  consumed_.insert(key);  // known even when absent, for "did you mean"
  if (!has(key)) return fallback;
  const YAML::Node n = node(key);
  const double v = yaml_number(n, file_, key_path(key), static_cast<double>(min), static_cast<double>(max));
  if (v != std::floor(v)) fail_at(n, key, "expected an integer, found " + n.Scalar());
  return static_cast<int>(v);
}

bool YamlMap::boolean(const std::string& key, bool fallback) {
  consumed_.insert(key);  // known even when absent, for "did you mean"
  if (!has(key)) return fallback;
  const YAML::Node n = node(key);
  if (n.IsScalar()) {
    const std::string& t = n.Scalar();
    if (t == "true" || t == "yes" || t == "on") return true;
    if (t == "false" || t == "no" || t == "off") return false;
  }
  fail_at(n, key, "expected true or false, found " + describe(n));
}

std::string YamlMap::string(const std::string& key, const std::string& fallback) {
  consumed_.insert(key);  // known even when absent, for "did you mean"
  if (!has(key)) return fallback;
  const YAML::Node n = node(key);
  if (!n.IsScalar()) fail_at(n, key, "expected a string, found " + describe(n));
  return n.Scalar();
}

std::string YamlMap::choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
  const std::string v = string(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  const std::string near = nearest_name(v, allowed);
  fail_at(node_[key], key, "expected one of " + list + ", found '" + v + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

void YamlMap::finish() const {
  if (!node_ || !node_.IsMap()) return;
  std::vector<std::string> known(consumed_.begin(), consumed_.end());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (consumed_.count(k)) continue;
    const std::string near = nearest_name(k, known);
    std::string known_list;
    for (const auto& c : known) known_list += (known_list.empty() ? "" : ", ") + c;
    yaml_fail(file_, it->first.Mark(), key_path(k),
              "unknown key" + (near.empty() ? std::string() : " (did you mean '" + near + "'?)") + "; known keys: " + known_list);
  }
}

}  // namespace skyrender
