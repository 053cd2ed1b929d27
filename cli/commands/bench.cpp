#include "cli/commands/bench.h"

#include <unistd.h>

#include <cstdio>
#include <exception>
#include <memory>

#include <tbb/global_control.h>

#include "core/bench_suite/bench_runner.h"
#include "core/bench_suite/bench_suite.h"
#include "cli/run_command.h"
#include "core/common/error.h"

namespace skyrender {

int run_bench(const BenchCommandOptions& o) {
  return run_command("bench", [&] {
    std::unique_ptr<tbb::global_control> threads;
    if (o.threads > 0) threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);
    if (o.out_dir.empty()) throw InputError("--out: an output folder is required");
    const BenchSuite suite = load_suite(o.suite_file);
    BenchRunOptions run;
    run.out_dir = o.out_dir;
    run.progress = ::isatty(STDERR_FILENO) != 0;
    const BenchRunResult r = run_suite(suite, run);
    for (const BenchSkippedModel& s : r.skipped) std::fprintf(stderr, "skyrender bench: skipped model '%s': %s\n", s.model.c_str(), s.reason.c_str());
    if (!r.truth_available)
      std::fprintf(stderr, "skyrender bench: the truth model '%s' rendered no scene: the error columns are empty\n", suite.truth.c_str());
    std::fprintf(stderr, "skyrender bench: %zu rows (%zu scenes) in %s/bench.csv\n", r.rows.size(), suite.scenes.size(), o.out_dir.c_str());
    return 0;
  });
}

}  // namespace skyrender
