#include "cli/commands/diff.h"

#include <cstdio>
#include <exception>
#include <string>

#include "cli/run_command.h"
#include "core/common/error.h"
#include "core/compare/de2000_image.h"
#include "core/compare/image_diff.h"

namespace skyrender {
namespace {

std::string summary_line(const DiffCommandOptions& o, const ImageDiff& d, const std::vector<std::string>& failures) {
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "%s vs %s: %s %dx%d: DE2000 mean %.4g p95 %.4g max %.4g at (%d,%d); abs mean %.4g rms %.4g max %.4g at (%d,%d) channel %d, "
                "PSNR %.4g dB",
                o.a.c_str(), o.b.c_str(), d.kind.c_str(), d.width, d.height, d.de.mean, d.de.p95, d.de.max, d.de_max_x, d.de_max_y, d.mean_abs,
                d.rms, d.max_abs, d.max_abs_x, d.max_abs_y, d.max_abs_channel, d.psnr_db);
  std::string line = buf;
  if (o.max_abs >= 0.0) {
    std::snprintf(buf, sizeof buf, "; %llu of %llu values beyond abs %.4g and rel %.4g", static_cast<unsigned long long>(d.values_beyond),
                  static_cast<unsigned long long>(d.values_compared), o.max_abs, o.max_rel);
    line += buf;
  }
  if (d.nonfinite_a || d.nonfinite_b) {
    std::snprintf(buf, sizeof buf, "; NaN/Inf values A %llu B %llu", static_cast<unsigned long long>(d.nonfinite_a),
                  static_cast<unsigned long long>(d.nonfinite_b));
    line += buf;
  }
  if (failures.empty()) return line + ": PASS";
  std::string why;
  for (const auto& f : failures) why += (why.empty() ? "" : "; ") + f;
  return line + ": FAIL (" + why + ")";
}

}  // namespace

int run_diff(const DiffCommandOptions& o) {
  return run_command("diff", [&] {
    ImageDiffThresholds t;
    t.max_mean_de2000 = o.max_mean_de2000;
    t.max_abs = o.max_abs;
    t.max_rel = o.max_rel;
    const ImageDiff d = diff_images(o.a, o.b, t);
    const std::vector<std::string> failures = threshold_failures(d, t);
    if (!o.out.empty()) write_de2000_image(o.out, d.width, d.height, d.de2000);
    std::printf("%s\n", summary_line(o, d, failures).c_str());
    std::fflush(stdout);
    return failures.empty() ? 0 : 1;
  });
}

}  // namespace skyrender
