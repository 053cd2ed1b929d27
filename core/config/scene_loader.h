#pragma once
// Scene YAML -> Scene. Strict: unknown keys (with the nearest known key suggested), wrong types,
// values out of range, NaN or Inf, duplicate keys and malformed YAML are InputErrors whose one-line
// message is "FILE:LINE:COLUMN: key.path: what was expected". configs/scenes/reference.yaml lists
// every key with its default.
#include <string>

#include "core/scene/limits.h"  // the ranges the loader checks (kMaxFramePixels, ...)
#include "core/scene/scene.h"

namespace skyrender {

// Reads and validates a scene file. Relative paths inside it (heightmap, albedo, LUT, OCIO config)
// are relative to the scene file's folder; output.dir is relative to the working directory.
Scene load_scene(const std::string& file);

// The same from text; `file` names it in messages and is the base for relative paths.
Scene parse_scene(const std::string& yaml_text, const std::string& file);

}  // namespace skyrender
