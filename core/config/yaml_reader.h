#pragma once
// Strict reading of YAML mappings: every key is consumed by name, unknown keys are errors that
// suggest the nearest known key, duplicate keys are errors, every scalar is type- and
// range-checked, and every message names file:line:column and the key path (1-based positions).
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace skyrender {

class YamlMap {
 public:
  // `node` must be a mapping (or null/absent, read as empty); `path` is its key path, e.g. "output".
  YamlMap(const YAML::Node& node, std::string path, const std::string& file);

  // Whether the key is present; asking makes it a known key (for "did you mean" and the known
  // keys of an unknown-key message), as the readers below do.
  bool has(const std::string& key);
  YAML::Node node(const std::string& key);  // marks the key consumed
  YamlMap map(const std::string& key);      // a nested mapping (absent: empty)

  double number(const std::string& key, double fallback, double min, double max);
  int integer(const std::string& key, int fallback, long min, long max);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed);

  // Throws for the first key that was not consumed.
  void finish() const;

  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail_at(const YAML::Node& n, const std::string& key, const std::string& what) const;
  const std::string& file() const { return file_; }

 private:
  YAML::Node node_;
  std::string path_;
  const std::string& file_;
  std::set<std::string> consumed_;
};

// Parses YAML text that must be exactly one document. Syntax errors and a second document are
// InputErrors with file:line:column. A second document is found by scanning for a document
// marker after content, not by YAML::LoadAll, which allocates without end on some malformed
// input (yaml-cpp 0.7; fuzzing found it with a file of one ',').
YAML::Node load_one_document(const std::string& yaml_text, const std::string& file);

// Helpers for values that are not plain scalars.
[[noreturn]] void yaml_fail(const std::string& file, const YAML::Mark& mark, const std::string& key_path,
                            const std::string& what);
double yaml_number(const YAML::Node& n, const std::string& file, const std::string& key_path, double min, double max);

}  // namespace skyrender
