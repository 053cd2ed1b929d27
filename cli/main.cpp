// skyrender: the command line (docs/spec/cli.md is the contract). This file only parses; the
// work of each command is a function in cli/commands/.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <iostream>

#include "cli/commands/bake.h"
#include "cli/commands/fit_atmosphere.h"
#include "cli/commands/bench.h"
#include "cli/commands/diff.h"
#include "cli/commands/info.h"
#include "cli/commands/render.h"
#include "cli/commands/sky.h"
#include "core/common/error.h"
#include "core/common/text.h"
#include "core/scene/limits.h"
#include "core/sky/model_registry.h"

namespace sr = skyrender;

int main(int argc, char** argv) {
#if defined(SKYRENDER_KERNELS_AVX2)
  // The models' kernels were built for AVX2 (CMake SKYRENDER_AVX2, on where the build machine has
  // it): on a CPU without it they would die of an illegal instruction mid-frame. Say so instead.
  if (!__builtin_cpu_supports("avx2")) {
    std::fprintf(stderr, "skyrender: this build's model kernels need AVX2, which this CPU lacks (rebuild with "
                         "cmake -DSKYRENDER_AVX2=OFF)\n");
    return 3;
  }
#endif
  // The model list comes from the one registry (core/sky/model_registry.h).
  CLI::App app{"skyrender: batch renderer of daylight skies and aerial perspective for flight simulation.\nModels (--model, "
               "scene model.name):\n" + sr::model_help_text()};
  app.set_version_flag("--version", std::string("skyrender ") + SKYRENDER_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;

  // render ---------------------------------------------------------------------------------------
  sr::RenderCommandOptions render;
  CLI::App* r = app.add_subcommand("render", "Render a flight sequence: EXR (scene-linear) and/or PNG (OCIO) frames, fps.csv, run.json");
  r->add_option("scene", render.scene_file, "Scene YAML (every key documented in configs/scenes/reference.yaml)")->required();
  r->add_option("--out", render.out_dir, "Output folder (default: the scene's output.dir)");
  r->add_option("--model", render.model, "Atmosphere model, overriding the scene's model.name (default: the scene's; a wrong name is refused "
                                         "with the nearest suggested)");
  r->add_option("--frames", render.frames, "Render frames A to B-1 of the sequence (A:B; A must be a frame of the sequence, B past the end "
                                           "stops at the last; default: all)");
  r->add_option("--shard", render.shard, "Render the frames whose index mod N is I (I/N), e.g. for job arrays (default: 0/1, all)");
  r->add_flag("--resume", render.resume, "Skip frames whose files are already complete (with --formats none there are no files: nothing is "
                                         "skipped)");
  r->add_option("--threads", render.threads, "Worker threads, " + std::to_string(sr::kMinThreads) + ".." + std::to_string(sr::kMaxThreads) +
                                                 " (default: all cores)");
  r->add_option("--width", render.width, "Frame width in pixels, overriding output.width (default: the scene's; " +
                                             std::to_string(sr::kMinFrameSide_px) + ".." + std::to_string(sr::kMaxFrameSide_px) +
                                             ", at most " + std::to_string(sr::kMaxFramePixels) + " pixels a frame)");
  r->add_option("--height", render.height, "Frame height in pixels, overriding output.height (default: the scene's; " +
                                               std::to_string(sr::kMinFrameSide_px) + ".." + std::to_string(sr::kMaxFrameSide_px) +
                                               ", at most " + std::to_string(sr::kMaxFramePixels) + " pixels a frame)");
  r->add_option("--formats", render.formats, "Images to write, overriding output.formats: exr,png, exr, png or none (none: no images, only "
                                             "fps.csv and run.json, for timing; default: the scene's)");
  r->add_option("--aovs", render.aovs, "EXR layers beside the beauty R,G,B, overriding output.aovs: a comma-separated list of depth (Z, "
                                       "float32 m along the view ray; +inf for sky), transmittance, inscatter, object (X.R/G/B, inscatter and "
                                       "object in kcd/m^2 like the beauty), hit (0 sky, 1 terrain, 2 ground sphere), or all, or none; "
                                       "beauty = object * transmittance + inscatter, sky pixels: object 0, transmittance 0, inscatter the sky "
                                       "(default: the scene's, [] none)");
  r->callback([&] { exit_code = sr::run_render(render); });

  // sky ------------------------------------------------------------------------------------------
  sr::SkyCommandOptions sky;
  CLI::App* s = app.add_subcommand("sky", "Write a sky sample file (CSV: view directions, XYZ, spectra) of any model for one case");
  s->add_option("--model", sky.model, "Model name")->required();
  s->add_option("--altitude-m", sky.altitude_m, "Observer altitude above the ground, m (" + sr::format_number(sr::kMinAltitude_m) + ".." +
                                                    sr::format_number(sr::kMaxAltitude_m) + ", as a scene's flight)")
      ->required();
  s->add_option("--sun-zenith-deg", sky.sun_zenith_deg, "Solar zenith angle at the observer, degrees (" + sr::format_number(sr::kMinSunZenith_deg) +
                                                            ".." + sr::format_number(sr::kMaxSunZenith_deg) + ", as a scene's sun)")
      ->required();
  s->add_option("--turbidity", sky.turbidity, "Turbidity T (" + sr::format_number(sr::kMinTurbidity) + ".." + sr::format_number(sr::kMaxTurbidity) +
                                                  ", as a scene's atmosphere.turbidity; models state the range they cover), the "
                                                  "reference atmosphere's other keys kept (default: 3, or the --atmosphere file's)");
  s->add_option("--atmosphere", sky.atmosphere_file, "Atmosphere YAML: the keys of a scene's atmosphere: block (preset, turbidity or "
                                                     "aerosol_optical_depth_550, angstrom_alpha, ...; docs/atmosphere.md), as fit-atmosphere "
                                                     "writes it; not with --turbidity (default: the reference atmosphere)");
  s->add_option("--lut", sky.lut_file, "LUT file for the thesis model (default: the shipped configs/lut/default.lut)");
  s->add_option("--directions", sky.directions, "thesis271 (the thesis's 271-direction sky map) or a CSV view_zenith_deg,view_azimuth_deg")
      ->capture_default_str();
  s->add_option("--length-m", sky.length_m, "Aerial perspective of the first D metres of each view ray instead of the whole sky (" +
                                                sr::format_number(sr::kMinSegmentLength_m) + ".." + sr::format_number(sr::kMaxSegmentLength_m) +
                                                " m; default: the whole sky)");
  s->add_option("--cache-dir", sky.cache_dir, "Folder of precomputed tables (default: $XDG_CACHE_HOME/skyrender)");
  s->add_option("--out", sky.out_file, "Output CSV")->required();
  s->callback([&] { exit_code = sr::run_sky(sky); });

  // fit-atmosphere -------------------------------------------------------------------------------
  sr::FitAtmosphereOptions fit;
  CLI::App* f = app.add_subcommand("fit-atmosphere", "Fit the reference solver's atmosphere to measured sky files (Ceres) and write its "
                                                      "atmosphere: block, the residuals as comments");
  f->add_option("measured", fit.measured_files, "Measured sky CSVs of one site, fitted together (sun_zenith_deg= comment; "
                                                "view_zenith_deg,view_azimuth_deg,Y columns, optional x,y, flags, L360..L830)")
      ->required();
  f->add_option("--altitude-m", fit.altitude_m, "Observer altitude above the ground, m (" + sr::format_number(sr::kMinAltitude_m) + ".." +
                                                    sr::format_number(sr::kMaxAltitude_m) + ")")
      ->required();
  f->add_option("--out", fit.out_file, "Output atmosphere YAML (usable with --atmosphere and as a scene's atmosphere: block)")->required();
  f->add_option("--free", fit.free, "Comma-separated parameters to fit: aerosol_optical_depth_550, angstrom_alpha, "
                                    "aerosol_single_scattering_albedo, aerosol_g, aerosol_scale_height_m, ozone_column_du, ground_albedo")
      ->capture_default_str();
  f->add_option("--sun-exclude-deg", fit.sun_exclude_deg, "Leave out directions closer to the sun than this, degrees")->capture_default_str();
  f->add_option("--report", fit.report_file, "Per-sample CSV: measured and fitted luminance, relative error, chromaticity");
  f->add_option("--atmosphere", fit.atmosphere_file, "Atmosphere YAML holding the keys that stay fixed and the first guess of the free ones "
                                                     "(default: the reference atmosphere)");
  f->add_option("--cache-dir", fit.cache_dir, "Folder of precomputed tables (default: $XDG_CACHE_HOME/skyrender)");
  f->callback([&] { exit_code = sr::run_fit_atmosphere(fit); });

  // bench ----------------------------------------------------------------------------------------
  sr::BenchCommandOptions bench;
  CLI::App* bn = app.add_subcommand("bench", "Render every scene of a suite with every model: bench.csv (speed against error vs the truth model), bench.json, frames and error maps");
  bn->add_option("suite", bench.suite_file, "Suite YAML (every key documented in configs/bench/suite.yaml)")->required();
  bn->add_option("--out", bench.out_dir, "Output folder: bench.csv, bench.json, one folder of frames and error maps per scene")->required();
  bn->add_option("--threads", bench.threads, "Worker threads (default: all cores)")->check(CLI::Range(sr::kMinThreads, sr::kMaxThreads));
  bn->callback([&] { exit_code = sr::run_bench(bench); });

  // bake -----------------------------------------------------------------------------------------
  sr::BakeOptions bake;
  CLI::App* b = app.add_subcommand("bake", "Bake the thesis model's Perez LUT from the reference solver (one Ceres fit per map)");
  b->add_option("--config", bake.config_file, "LUT grid config (default: configs/lut/default.yaml)");
  b->add_option("--out", bake.out_file, "Output LUT file")->required();
  b->add_option("--report", bake.report_file, "Per-cell fit report CSV (RMS and max relative error of Y, max |dx|, |dy|, iterations)");
  b->add_option("--threads", bake.threads, "Worker threads (default: all cores)")->check(CLI::Range(sr::kMinThreads, sr::kMaxThreads));
  b->callback([&] { exit_code = sr::run_bake(bake); });

  // info -----------------------------------------------------------------------------------------
  sr::InfoOptions info;
  CLI::App* i = app.add_subcommand("info", "Print a LUT's header, grid, input hash, checksum, fit errors and valid range");
  i->add_option("lut", info.lut_file, "LUT file")->required();
  i->callback([&] { exit_code = sr::run_info(info); });

  // diff -----------------------------------------------------------------------------------------
  sr::DiffCommandOptions diff;
  CLI::App* d = app.add_subcommand("diff", "Compare two frames (EXR with EXR, PNG with PNG): CIEDE2000 on display values, numeric differences; exit 1 beyond the thresholds");
  d->add_option("a", diff.a, "First image (EXR or PNG)")->required();
  d->add_option("b", diff.b, "Second image, the same size and kind")->required();
  d->add_option("--out", diff.out, "Write a false-colour CIEDE2000 image (.exr with a de2000 channel, or .png)");
  d->add_option("--max-mean-de2000", diff.max_mean_de2000, "Largest mean CIEDE2000 that passes")->capture_default_str();
  d->add_option("--max-abs", diff.max_abs, "Fail values beyond this absolute difference (EXR: kcd/m^2, PNG: 0..1) and --max-rel");
  d->add_option("--max-rel", diff.max_rel, "With --max-abs: a value fails only if also beyond this fraction of its magnitude")->capture_default_str();
  d->callback([&] { exit_code = sr::run_diff(diff); });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // usage errors are bad input (docs/spec/cli.md: exit 2)
  }
  return exit_code;
}
