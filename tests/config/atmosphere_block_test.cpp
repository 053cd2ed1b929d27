// The atmosphere: block (core/config/atmosphere_block.h) as scenes, suites and --atmosphere read
// it: presets and their overrides, the two spellings of the aerosol amount and their exclusion,
// the --atmosphere file in both layouts, and a written block reading back to the same bits.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/atmosphere/aerosol_amount.h"
#include "core/atmosphere/aerosol_presets.h"
#include "core/common/error.h"
#include "core/config/atmosphere_block.h"
#include "core/config/scene_loader.h"

namespace skyrender {
namespace {

const std::string kFlight = "flight:\n  keyframes:\n    - {time_s: 0, position_m: [0, 0, 1000]}\n";

AtmosphereParameters scene_atmosphere(const std::string& block) { return parse_scene(kFlight + "atmosphere:\n" + block, "scene.yaml").atmosphere; }

std::string error_of(const std::string& block) {
  try {
    scene_atmosphere(block);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AtmosphereBlock, OpticalDepthGivesTheTurbidity) {
  const AtmosphereParameters a = scene_atmosphere("  aerosol_optical_depth_550: 0.07\n");
  EXPECT_NEAR(aerosol_optical_depth_550(a), 0.07, 1e-12);
  EXPECT_NEAR(a.turbidity, 1.0 + 0.07 / 0.10846, 1e-4);
  // Through the scene's own molecules: a US 1976 atmosphere has another tau_R(550).
  const AtmosphereParameters u = scene_atmosphere("  molecular_profile: us1976\n  aerosol_optical_depth_550: 0.07\n");
  EXPECT_NEAR(aerosol_optical_depth_550(u), 0.07, 1e-12);
  EXPECT_NE(u.turbidity, a.turbidity);
}

TEST(AtmosphereBlock, PresetSetsTheAerosolAndKeysOverrideIt) {
  const AerosolPreset& m = *find_aerosol_preset("maritime_clean");
  const AtmosphereParameters a = scene_atmosphere("  preset: maritime_clean\n");
  EXPECT_EQ(a.angstrom_alpha, m.angstrom_alpha);
  EXPECT_EQ(a.aerosol_single_scattering_albedo, m.single_scattering_albedo);
  EXPECT_EQ(a.aerosol_g, m.aerosol_g);
  EXPECT_NEAR(aerosol_optical_depth_550(a), m.optical_depth_550, 1e-12);
  EXPECT_EQ(a.ozone_column_du, AtmosphereParameters{}.ozone_column_du);  // not an aerosol key
  const AtmosphereParameters b = scene_atmosphere("  preset: maritime_clean\n  turbidity: 4\n  aerosol_g: 0.5\n");
  EXPECT_EQ(b.turbidity, 4.0);
  EXPECT_EQ(b.aerosol_g, 0.5);
  EXPECT_EQ(b.angstrom_alpha, m.angstrom_alpha);
  EXPECT_EQ(scene_atmosphere("  preset: reference\n"), AtmosphereParameters{});
}

TEST(AtmosphereBlock, ErrorsNameLineKeyAndCause) {
  EXPECT_NE(error_of("  turbidity: 2\n  aerosol_optical_depth_550: 0.1\n")
                .find("scene.yaml:6:30: atmosphere.aerosol_optical_depth_550: give the aerosol amount once"),
            std::string::npos);
  EXPECT_NE(error_of("  preset: urbn\n").find("scene.yaml:5:11: atmosphere.preset: unknown aerosol type 'urbn'; expected one of reference,"),
            std::string::npos);
  EXPECT_NE(error_of("  aerosol_optical_depth_550: -0.1\n").find("atmosphere.aerosol_optical_depth_550: expected a number in [0, 2.06"),
            std::string::npos);
  EXPECT_NE(error_of("  aerosol_optical_depth_550: .nan\n").find("expected a finite number"), std::string::npos);
  EXPECT_NE(error_of("  prest: urban\n").find("atmosphere.prest: unknown key (did you mean 'preset'?)"), std::string::npos);
}

class AtmosphereFile : public ::testing::Test {
 protected:
  std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "atmosphere_block_test";
  void SetUp() override { std::filesystem::create_directories(dir); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  }
};

TEST_F(AtmosphereFile, ReadsTopLevelKeysOrOneAtmosphereBlock) {
  const AtmosphereParameters a = load_atmosphere_file(write("top.yaml", "turbidity: 2.5\naerosol_g: 0.7\n"));
  const AtmosphereParameters b = load_atmosphere_file(write("block.yaml", "atmosphere:\n  turbidity: 2.5\n  aerosol_g: 0.7\n"));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.turbidity, 2.5);
  EXPECT_EQ(a.aerosol_g, 0.7);
  EXPECT_EQ(a.angstrom_alpha, AtmosphereParameters{}.angstrom_alpha);
}

TEST_F(AtmosphereFile, WrittenBlockReadsBackToTheSameBits) {
  AtmosphereParameters p;
  p.turbidity = turbidity_for_aerosol_optical_depth_550(p, 0.0645);
  p.angstrom_alpha = 0.8;
  p.aerosol_single_scattering_albedo = 0.8;
  p.aerosol_g = 0.7;
  p.ozone_column_du = 331.25;
  p.molecular_profile = MolecularProfile::kUs1976;
  EXPECT_EQ(load_atmosphere_file(write("round.yaml", atmosphere_block_yaml(p))), p);
}

TEST_F(AtmosphereFile, ErrorsNameTheFile) {
  try {
    load_atmosphere_file(write("bad.yaml", "turbidity: 2\nwhat: 1\n"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2:1: what: unknown key"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_atmosphere_file((dir / "missing.yaml").string()), InputError);
  EXPECT_THROW(load_atmosphere_file(write("list.yaml", "- 1\n- 2\n")), InputError);
}

}  // namespace
}  // namespace skyrender
