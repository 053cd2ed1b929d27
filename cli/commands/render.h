#pragma once
// `skyrender render SCENE.yaml [--out DIR] [--model NAME] [--frames A:B] [--shard I/N] [--resume]
//                   [--threads N] [--width W] [--height H] [--formats exr,png|exr|png|none] [--aovs LIST]`
#include <optional>
#include <string>

namespace skyrender {

// As given on the command line; an option not given is nullopt (the scene's value stands). Every
// value is checked by run_render and render_sequence with the limits of the scene key it
// replaces (core/scene/limits.h).
struct RenderCommandOptions {
  std::string scene_file;
  std::optional<std::string> out_dir;
  std::optional<std::string> model;
  std::optional<std::string> frames;  // "A:B"
  std::optional<std::string> shard;   // "I/N"
  bool resume = false;
  std::optional<int> threads;         // not given: all cores
  std::optional<int> width, height;
  std::optional<std::string> formats;  // "exr,png", "exr", "png", "none"
  std::optional<std::string> aovs;     // "depth,transmittance,inscatter,object,hit", "all", "none"
};

// Returns the exit code: 0 done, 2 bad input, 3 failure while running, 130 interrupted.
int run_render(const RenderCommandOptions& options);

}  // namespace skyrender
