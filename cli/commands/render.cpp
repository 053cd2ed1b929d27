#include "cli/commands/render.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>

#include <tbb/global_control.h>

#include "cli/run_command.h"
#include "core/common/error.h"
#include "core/config/scene_loader.h"
#include "core/render/sequence.h"

namespace skyrender {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) {
  g_signal = sig;
  g_stop = true;
}

bool parse_pair(const std::string& text, char sep, int& a, int& b) {
  const auto pos = text.find(sep);
  if (pos == std::string::npos || pos == 0 || pos + 1 == text.size()) return false;
  try {
    std::size_t n1 = 0, n2 = 0;
    a = std::stoi(text.substr(0, pos), &n1);
    b = std::stoi(text.substr(pos + 1), &n2);
    return n1 == pos && n2 == text.size() - pos - 1;
  } catch (...) {
    return false;
  }
}

}  // namespace

int run_render(const RenderCommandOptions& o) {
  return run_command("render", [&] {
    SequenceOptions seq;
    seq.out_dir = o.out_dir;
    seq.model = o.model;
    seq.resume = o.resume;
    seq.width = o.width;
    seq.height = o.height;
    seq.progress = ::isatty(STDERR_FILENO) != 0;
    if (!o.frames.empty()) {
      int a = 0, b = 0;
      if (!parse_pair(o.frames, ':', a, b) || a < 0 || b <= a)
        throw InputError("--frames " + o.frames + ": expected A:B with 0 <= A < B (frames A to B-1)");
      seq.frames = {a, b};
    }
    if (!o.shard.empty()) {
      if (!parse_pair(o.shard, '/', seq.shard_index, seq.shard_count) || seq.shard_count < 1 || seq.shard_index < 0 ||
          seq.shard_index >= seq.shard_count)
        throw InputError("--shard " + o.shard + ": expected I/N with 0 <= I < N");
    }
    std::unique_ptr<tbb::global_control> threads;
    if (o.threads > 0) threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);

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
                 (o.out_dir.empty() ? scene.output.dir : o.out_dir).c_str());
    return 0;
  });
}

}  // namespace skyrender
