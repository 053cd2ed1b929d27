#include "cli/commands/bake.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "core/common/atomic_file.h"
#include "cli/run_command.h"
#include "core/common/error.h"
#include "core/bake/bake.h"
#include "core/bake/bake_config.h"
#include "core/common/stopwatch.h"
#include "core/sky/perez_lut/lut_file.h"

namespace skyrender {

int run_bake(const BakeOptions& options) {
  return run_command("bake", [&] {
    if (options.out_file.empty()) throw InputError("--out FILE.lut is required");
    if (options.threads < 0) throw InputError("--threads must be 0 (all cores) or more");
    const BakeConfig config = options.config_file.empty()
                                  ? parse_bake_config(std::string(default_bake_config_yaml()), kDefaultBakeConfigName)
                                  : load_bake_config(options.config_file);
    const std::filesystem::path out = options.out_file;
    if (!out.parent_path().empty() && !std::filesystem::is_directory(out.parent_path()))
      throw InputError(out.string() + ": the folder does not exist");
    const SkySource source = make_sky_source(config);

    // Progress only on a terminal: logs and scripts get the one summary line.
    const bool terminal = ::isatty(::fileno(stderr)) != 0;
    BakeProgress progress;
    if (terminal)
      progress = [](std::size_t done, std::size_t total) {
        std::fprintf(stderr, "\rbake: %zu/%zu cells", done, total);
        if (done == total) std::fputc('\n', stderr);
      };
    const Stopwatch t0;
    const ThesisLut lut = bake_lut(config, source, options.threads, progress);
    const double seconds = t0.elapsed_s();

    write_lut(out, lut);
    if (!options.report_file.empty()) write_file_atomically(options.report_file, bake_report_csv(lut));
    double worst_rms = 0.0, worst_max = 0.0;
    for (const LutCell& c : lut.cells) {
      worst_rms = std::max(worst_rms, c.fit.rms_rel_Y);
      worst_max = std::max(worst_max, c.fit.max_rel_Y);
    }
    std::printf("bake: wrote %s: %zu cells from %s in %.1f s; worst RMS rel. Y error %.3g, worst direction %.3g\n",
                out.string().c_str(), lut.cells.size(), source.name.c_str(), seconds, worst_rms, worst_max);
    return 0;
  });
}

}  // namespace skyrender
