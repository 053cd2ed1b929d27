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

struct SequenceOptions {
  std::string out_dir;     // overrides output.dir when not empty
  std::string model;       // overrides model.name when not empty
  std::optional<std::pair<int, int>> frames;  // [first, last) frame indices
  int shard_index = 0;     // render frames whose index mod shard_count == shard_index
  int shard_count = 1;
  bool resume = false;     // skip frames whose files are complete
  int width = 0, height = 0;  // override output size when > 0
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

// Throws InputError (exit 2) for scenes the renderer cannot do (a camera below the terrain, a model
// that refuses the conditions, a bad OCIO view), RunError (exit 3) for failures while running.
// `stop` is polled between frames: when set, the current frame is finished, logs are flushed and
// the result says interrupted.
SequenceResult render_sequence(const Scene& scene, const SequenceOptions& options, const std::atomic<bool>* stop = nullptr);

// "frame_00042.exr"
std::string frame_file_name(int frame, const char* extension);

}  // namespace skyrender
