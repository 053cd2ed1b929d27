#pragma once
// A small LUT baked from the synthetic Perez source (exact Perez skies), shared by the tests.
// ctest runs every test in its own process, so the LUT is baked once and kept in the temporary
// folder under its input hash (the bake is deterministic and the file is checksummed, so a kept
// file is the same bytes a fresh bake would give; a corrupt one is re-baked).
#include <filesystem>
#include <string>

#include "core/common/error.h"
#include "core/bake/bake.h"
#include "core/bake/bake_config.h"
#include "core/sky/perez_lut/lut_file.h"

namespace skyrender::test {

inline BakeConfig small_synthetic_config(double noise = 0.0) {
  BakeConfig c;
  c.grid.layer_altitudes_m = {0.0, 6000.0, 12000.0, 20000.0, 30000.0};
  c.grid.turbidities = {1.5, 3.0, 6.0, 10.0};
  c.grid.sun_zeniths_deg = {0.0, 30.0, 60.0, 80.0, 90.0};
  c.directions = DirectionSet::kDense;
  c.horizon_mapping = HorizonMapping::kRemappedZenith;
  c.source = SkySourceKind::kSynthetic;
  c.synthetic_noise = noise;
  return c;
}

inline const ThesisLut& small_synthetic_lut() {
  static const ThesisLut lut = [] {
    const BakeConfig c = small_synthetic_config();
    const SkySource source = make_sky_source(c);
    const std::filesystem::path kept = std::filesystem::temp_directory_path() /
                                       ("skyrender_thesis_test_" + std::to_string(bake_input_hash(c, source)) + ".lut");
    try {
      if (std::filesystem::exists(kept)) return read_lut(kept);
    } catch (const InputError&) {
    }
    ThesisLut fresh = bake_lut(c, source, 2);
    write_lut(kept, fresh);
    return fresh;
  }();
  return lut;
}

}  // namespace skyrender::test
