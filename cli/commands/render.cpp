#include "cli/commands/render.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <tuple>

#include <tbb/global_control.h>

#include "cli/run_command.h"
#include "core/common/error.h"
#include "core/config/scene_loader.h"
#include "core/render/sequence.h"
#include "core/scene/limits.h"

namespace skyrender {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) {
  g_signal = sig;
  g_stop = true;
}

}  // namespace

int run_render(const RenderCommandOptions& o) {
  return run_command("render", [&] {
    // The options' own forms first; their values against the scene (frame size, frame range,
    // model name, formats, AOVs) are render_sequence's apply_overrides, before anything is built.
    SequenceOptions seq;
    seq.out_dir = o.out_dir;
    seq.model = o.model;
    seq.resume = o.resume;
    seq.width = o.width;
    seq.height = o.height;
    seq.formats = o.formats;
    seq.aovs = o.aovs;
    seq.progress = ::isatty(STDERR_FILENO) != 0;
    if (o.frames) seq.frames = parse_frames_option(*o.frames);
    if (o.shard) std::tie(seq.shard_index, seq.shard_count) = parse_shard_option(*o.shard);
    std::unique_ptr<tbb::global_control> threads;
    if (o.threads) {
      check_option_range("--threads", *o.threads, kMinThreads, kMaxThreads);
      threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, *o.threads);
    }

    const Scene scene = load_scene(o.scene_file);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const SequenceResult r = render_sequence(scene, seq, &g_stop);
    if (r.interrupted) {
      std::fprintf(stderr, "skyrender: interrupted by signal %d after %d frame(s); finished frames are complete, --resume continues\n",
                   g_signal.load(), r.frames_rendered);
      return 128 + (g_signal.load() ? g_signal.load() : SIGINT);
    }
    std::fprintf(stderr, "skyrender: rendered %d frame(s)%s into %s\n", r.frames_rendered,
                 r.frames_skipped ? (", skipped " + std::to_string(r.frames_skipped) + " complete").c_str() : "",
                 o.out_dir.value_or(scene.output.dir).c_str());
    return 0;
  });
}

}  // namespace skyrender
