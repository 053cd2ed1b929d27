// `precomputed` behind the AtmosphereModel interface, on coarse tables (behaviour, not accuracy:
// precomputed_accuracy_test.cpp): names and refusals, identity, the disk cache, nothing rebuilt
// per frame, batch forms equal to the per-direction ones, finite and bounded answers everywhere.
#include "core/sky/precomputed/precomputed_model.h"

#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/common/math_constants.h"
#include "core/radiative/reference_solver.h"

namespace skyrender {
namespace {

PrecomputedModelSettings coarse() {
  PrecomputedModelSettings s;
  s.cache_dir = SKYRENDER_TEST_TABLE_CACHE_DIR;
  s.reference_resolution_scale = 0.6;
  s.sizes.r = 8, s.sizes.mu = 16, s.sizes.mu_s = 8, s.sizes.phi = 5;
  s.sizes.mie_r = 4, s.sizes.mie_mu = 8, s.sizes.mie_mu_s = 4, s.sizes.mie_phi = 3;
  return s;
}

glm::dvec3 direction(double theta_deg, double phi_deg) {
  return {std::sin(theta_deg * kDegToRad) * std::cos(phi_deg * kDegToRad), std::sin(theta_deg * kDegToRad) * std::sin(phi_deg * kDegToRad),
          std::cos(theta_deg * kDegToRad)};
}

TEST(PrecomputedModel, NameRangeAndRefusals) {
  PrecomputedModel m(AtmosphereParameters{}, coarse());
  EXPECT_EQ(m.name(), "precomputed");
  EXPECT_FALSE(m.valid_range().empty());
  EXPECT_FALSE(m.refuse({0.0, 0.0}).has_value());
  EXPECT_FALSE(m.refuse({60000.0, 100.0 * kDegToRad}).has_value());
  EXPECT_TRUE(m.refuse({60001.0, 0.0}).has_value());
  EXPECT_TRUE(m.refuse({-1.0, 0.0}).has_value());
  EXPECT_TRUE(m.refuse({1000.0, 100.5 * kDegToRad}).has_value());
  EXPECT_THROW(m.prepare({1000.0, 101.0 * kDegToRad}), InputError);
}

// Provenance: the identity names the reference solver's version and the table sizes, and changes
// with the atmosphere (any parameter) and the sizes.
TEST(PrecomputedModel, IdentityChangesWithTheAtmosphereAndTheSizes) {
  const PrecomputedModel a(AtmosphereParameters{}, coarse());
  EXPECT_NE(a.identity().find(reference_solver_version()), std::string::npos) << a.identity();
  EXPECT_NE(a.identity().find(coarse().sizes.describe()), std::string::npos) << a.identity();
  AtmosphereParameters p;
  p.turbidity = 5.0;
  EXPECT_NE(PrecomputedModel(p, coarse()).identity(), a.identity());
  p = AtmosphereParameters{};
  p.ground_albedo = 0.3;
  EXPECT_NE(PrecomputedModel(p, coarse()).identity(), a.identity());
  p = AtmosphereParameters{};
  p.ozone_column_du = 350.0;
  EXPECT_NE(PrecomputedModel(p, coarse()).identity(), a.identity());
  PrecomputedModelSettings s = coarse();
  s.sizes.phi = 6;
  EXPECT_NE(PrecomputedModel(AtmosphereParameters{}, s).identity(), a.identity());
  EXPECT_NE(PrecomputedModel(AtmosphereParameters{}, s).table_key(), a.table_key());
}

// The tables come back from the disk cache bit for bit; prepare() builds nothing per frame.
TEST(PrecomputedModel, CachedTablesAndNothingPerFrame) {
  PrecomputedModel a(AtmosphereParameters{}, coarse());
  EXPECT_TRUE(a.prepare({1000.0, 0.5}));
  EXPECT_FALSE(a.prepare({1000.0, 0.5}));
  PrecomputedModel b(AtmosphereParameters{}, coarse());
  EXPECT_TRUE(b.prepare({2000.0, 0.7}));
  EXPECT_TRUE(b.loaded_from_cache());
  EXPECT_EQ(a.tables().air, b.tables().air);
  EXPECT_EQ(a.tables().ground, b.tables().ground);
  EXPECT_EQ(b.rebuild_count(), 1u);
  EXPECT_TRUE(b.prepare({2100.0, 0.7}));
  EXPECT_EQ(b.rebuild_count(), 2u);
}

// The cache file reads back bit for bit, and a file that is not tables of this key (another key,
// truncated, trailing bytes, not tables at all) is refused with the file's name, never half read.
TEST(PrecomputedModel, CacheFileReadsBackOrIsRefused) {
  PrecomputedModel m(AtmosphereParameters{}, coarse());
  m.prepare({1000.0, 0.5});
  const std::string key = m.table_key();
  const std::string bytes = m.tables().serialize(key);
  const std::filesystem::path dir = std::filesystem::path(SKYRENDER_TEST_TABLE_CACHE_DIR) / "read-test";
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& content) {
    const std::filesystem::path p = dir / name;
    std::ofstream(p, std::ios::binary) << content;
    return p;
  };
  const PrecomputedTables back = PrecomputedTables::read(write("whole.bin", bytes), key);
  EXPECT_EQ(back.air, m.tables().air);
  EXPECT_EQ(back.ground, m.tables().ground);
  const auto refused = [&](const std::filesystem::path& p, const std::string& k, const char* why) {
    try {
      PrecomputedTables::read(p, k);
      ADD_FAILURE() << p << ": read, expected " << why;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(p.string()), std::string::npos) << what;
      EXPECT_NE(what.find(why), std::string::npos) << what;
    }
  };
  refused(write("truncated.bin", bytes.substr(0, bytes.size() - 5)), key, "truncated");
  refused(write("trailing.bin", bytes + "x"), key, "trailing bytes");
  refused(write("other.bin", bytes), key + " ", "other inputs");
  refused(write("not.bin", "not tables at all"), key, "not precomputed tables");
  refused(dir / "missing.bin", key, "cannot open");
  std::filesystem::remove_all(dir);
}

// The batch forms give the per-direction answers (the same float code per lane) exactly.
TEST(PrecomputedModel, BatchEqualsPerDirection) {
  PrecomputedModel m(AtmosphereParameters{}, coarse());
  for (double alt : {0.0, 3000.0, 30000.0}) {
    m.prepare({alt, 70.0 * kDegToRad});
    ViewBatch b;
    for (int i = 0; i < 203; ++i) {
      const glm::dvec3 v = direction(180.0 * i / 202.0, 37.0 * i);
      b.push(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z), 10.0f + 3000.0f * i);
    }
    b.pad();
    RgbBatch sky, t, s;
    m.sky_radiance_batch(b, sky);
    m.segment_batch(b, t, s);
    for (int i = 0; i < b.count; ++i) {
      const glm::dvec3 v(b.x[i], b.y[i], b.z[i]);
      const Rgb c = m.sky_radiance(v);
      const SegmentLight l = m.segment(v, b.length_m[i]);
      EXPECT_EQ(sky.at(i).r, c.r) << i;
      EXPECT_EQ(sky.at(i).b, c.b) << i;
      EXPECT_EQ(t.at(i).g, l.transmittance.g) << i;
      EXPECT_EQ(s.at(i).r, l.inscatter.r) << i;
      EXPECT_EQ(s.at(i).b, l.inscatter.b) << i;
    }
  }
}

// The in-scatter volume's blocks are computed when a pixel first reads them: a frame that reads
// some of them, then a frame of another observer and sun read lazily, give the bits of that frame
// with its whole volume computed first (a block read before it is computed, or left over from the
// previous frame, or depending on which blocks were computed before it, would not); and a narrow
// view computes only some of the blocks.
TEST(PrecomputedModel, VolumeReadLazilyGivesTheBitsOfTheWholeVolume) {
  ViewBatch wide, narrow;
  for (int i = 0; i < 251; ++i) {
    const glm::dvec3 v = direction(180.0 * i / 250.0, 41.0 * i);
    wide.push(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z), 5.0f + 2500.0f * i);
    const glm::dvec3 n = direction(85.0 + 10.0 * (i % 16) / 15.0, 100.0 + 20.0 * (i / 16) / 15.0);
    narrow.push(static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z), 100.0f + 700.0f * i);
  }
  wide.pad(), narrow.pad();
  PrecomputedModel lazy(AtmosphereParameters{}, coarse()), whole(AtmosphereParameters{}, coarse());
  RgbBatch t, s, t_whole, s_whole;
  lazy.prepare({1500.0, 40.0 * kDegToRad});
  lazy.segment_batch(narrow, t, s);
  EXPECT_GT(lazy.inscatter_blocks_ready(), 0u);
  EXPECT_LT(lazy.inscatter_blocks_ready(), lazy.inscatter_blocks() / 4);
  for (const SkyConditions c : {SkyConditions{9000.0, 75.0 * kDegToRad}, SkyConditions{0.0, 92.0 * kDegToRad}}) {
    lazy.prepare(c);
    EXPECT_EQ(lazy.inscatter_blocks_ready(), 0u);
    lazy.segment_batch(wide, t, s);
    whole.prepare(c);
    whole.fill_inscatter_volume();
    EXPECT_EQ(whole.inscatter_blocks_ready(), whole.inscatter_blocks());
    whole.segment_batch(wide, t_whole, s_whole);
    for (int i = 0; i < wide.count; ++i) {
      const Rgb a = s.at(i), b = s_whole.at(i), ta = t.at(i), tb = t_whole.at(i);
      ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << c.observer_altitude_m << " view " << i << ": " << a.g << " vs " << b.g;
      ASSERT_EQ(std::memcmp(&ta, &tb, sizeof ta), 0) << i;
    }
  }
}

// Finite, non-negative, transmittance in [0, 1] at extremes: the ground, 60 km, the sun at the
// zenith and 100 deg, straight up and down, the horizon, lengths 0 to past the ground sphere.
TEST(PrecomputedModel, FiniteAndBoundedEverywhere) {
  PrecomputedModel m(AtmosphereParameters{}, coarse());
  for (double alt : {0.0, 1.0, 500.0, 12000.0, 59999.0, 60000.0}) {
    for (double sun : {0.0, 45.0, 89.9, 90.0, 95.0, 100.0}) {
      m.prepare({alt, sun * kDegToRad});
      for (double th = 0.0; th <= 180.0; th += 0.5) {
        for (double ph : {0.0, 45.0, 180.0}) {
          const glm::dvec3 v = direction(th, ph);
          const Rgb c = m.sky_radiance(v);
          ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) << alt << " " << sun << " " << th;
          ASSERT_TRUE(c.r >= 0 && c.g >= 0 && c.b >= 0);
          for (double d : {0.0, 1.0, 1e3, 1e5, 1e6, 1e7}) {
            const SegmentLight l = m.segment(v, d);
            for (float x : {l.transmittance.r, l.transmittance.g, l.transmittance.b})
              ASSERT_TRUE(std::isfinite(x) && x >= 0.0f && x <= 1.0f) << alt << " " << sun << " " << th << " " << d;
            for (float x : {l.inscatter.r, l.inscatter.g, l.inscatter.b})
              ASSERT_TRUE(std::isfinite(x) && x >= 0.0f) << alt << " " << sun << " " << th << " " << d;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace skyrender
