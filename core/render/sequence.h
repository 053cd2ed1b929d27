#pragma once
// The render of a flight sequence: config -> scene -> (model set-up) -> per frame: ray cast ->
// shade -> write. Owns the once-per-sequence work (terrain, BVH, lighting tables, model) and the
// per-frame loop with its logs, progress line, frame selection (ranges, shards, resume) and
// interruption.
#include <atomic>
#include <optional>
#include <string>
#include <utility>

#include "core/scene/scene.h"

namespace skyrender {

// The command line's overrides of the scene; each is checked by render_sequence against the limits
// of the scene key it replaces (core/scene/limits.h), before anything is built, and an error names
// the option.
struct SequenceOptions {
  std::optional<std::string> out_dir;   // --out: output.dir
  std::optional<std::string> model;     // --model: model.name
  std::optional<std::pair<int, int>> frames;  // --frames: [first, last) frame indices; first within the sequence
  int shard_index = 0;     // --shard: render frames whose index mod shard_count == shard_index
  int shard_count = 1;
  bool resume = false;     // --resume: skip frames whose files are complete (none without files)
  std::optional<int> width, height;     // --width, --height: output.width, output.height
  std::optional<std::string> formats;   // --formats: "exr,png", "exr", "png" or "none" for output.formats
  std::optional<std::string> aovs;      // --aovs: "depth,transmittance,...", "all" or "none" for output.aovs
  bool progress = false;   // a progress line on stderr
};

struct SequenceResult {
  int frames_in_sequence = 0;
  int frames_selected = 0;
  int frames_rendered = 0;
  int frames_skipped = 0;  // complete from an earlier run (--resume)
  bool interrupted = false;
  std::uint64_t nonfinite_pixels = 0;
};

// Throws InputError (exit 2) for overrides out of range, and for scenes the renderer cannot do (a
// camera below the terrain, a model that refuses the conditions, a bad OCIO view), all before the
// output folder is created; RunError (exit 3) for failures while running.
// `stop` is polled between frames: when set, the current frame is finished, logs are flushed and
// the result says interrupted.
SequenceResult render_sequence(const Scene& scene, const SequenceOptions& options, const std::atomic<bool>* stop = nullptr);

// "frame_00042.exr"
std::string frame_file_name(int frame, const char* extension);

}  // namespace skyrender
