// core/output: the EXR writer's units, clamping and metadata read back through OIIO, atomic writes
// (no temporary file left, nothing at the final name on failure), fps.csv's contract header and
// its rows merged by frame, and run.json's escaping and non-finite numbers.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <cstring>
#include <limits>
#include <map>
#include <utility>
#include <vector>
#include <sstream>

#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>

#include "core/common/error.h"
#include "core/output/exr_encoder.h"
#include "core/output/half_conversion.h"
#include "core/output/image_writers.h"
#include "core/output/run_log.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("skyrender_output_test_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::size_t files_in(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(ExrWriter, WritesKcdPerSquareMetreClampsToHalfAndKeepsMetadata) {
  TempDir dir;
  FrameImage image(4, 2);
  image.at(0, 0) = Rgb{1000.0f, 2000.0f, 500.0f};                // 1, 2, 0.5 kcd/m^2
  image.at(1, 0) = Rgb{1e9f, 1.0f, 0.0f};                         // beyond half's range
  image.at(2, 1) = Rgb{0.25f, 0.5f, 0.75f};                       // below half's normal range in kcd
  const Metadata meta = {{"skyrender:model", std::string("none")}, {"skyrender:frame", 7}, {"skyrender:turbidity", 2.5f}};
  for (const char* compression : {"piz", "zip", "none"}) {
  SCOPED_TRACE(compression);
  const fs::path path = dir.path / (std::string(compression) + ".exr");
  write_exr(path.string(), image, meta, compression);
  EXPECT_EQ(files_in(dir.path), 1u) << "a temporary file was left behind";
  Metadata read_meta;
  const FrameImage back = read_image(path.string(), &read_meta);
  ASSERT_EQ(back.width, 4);
  ASSERT_EQ(back.height, 2);
  // The file holds kcd m^-2 (read_image returns the file's values): half precision, 1e-3 relative.
  EXPECT_NEAR(back.at(0, 0).r, 1.0f, 1e-3f);
  EXPECT_NEAR(back.at(0, 0).g, 2.0f, 2e-3f);
  EXPECT_NEAR(back.at(0, 0).b, 0.5f, 5e-4f);
  EXPECT_TRUE(std::isfinite(back.at(1, 0).r)) << "a value beyond half's range must clamp, not become Inf";
  EXPECT_EQ(back.at(1, 0).r, 65504.0f);
  EXPECT_NEAR(back.at(2, 1).g, 0.5f / kExrUnit_cd_m2, 1e-3f * 0.5f / kExrUnit_cd_m2);
  bool model = false, frame = false, units = false;
  for (const MetadataValue& m : read_meta) {
    const std::string* v = std::get_if<std::string>(&m.value);
    if (!v) continue;
    if (m.name == "skyrender:model") model = *v == "none";
    if (m.name == "skyrender:frame") frame = *v == "7";
    if (m.name == "skyrender:to_cd_m2") units = *v == "1000";
  }
  EXPECT_TRUE(model);
  EXPECT_TRUE(frame);
  EXPECT_TRUE(units);
  fs::remove(path);
  }
}

// Every channel's values and every attribute of a file, as OIIO reads them.
struct ExrAsRead {
  std::vector<std::string> channels;
  std::vector<float> values;
  std::map<std::string, std::string> attributes;
  int z_channel = -1;
};
ExrAsRead read_exr(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
  ExrAsRead r;
  if (!in) return r;
  const OIIO::ImageSpec& spec = in->spec();
  r.channels = spec.channelnames;
  r.z_channel = spec.z_channel;
  r.values.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, r.values.data())) << in->geterror();
  for (const auto& a : spec.extra_attribs) r.attributes[a.name().string()] = a.type().c_str() + std::string(" ") + a.get_string();
  return r;
}

// The frames' own EXR encoder (none, zip, zips: exr_encoder.h; the fast deflate encoder and
// libdeflate's levels) against OIIO's writer with OpenEXR's lossless piz, read back through OIIO
// (OpenEXR's zlib inflater): the same channels, the same values bit for
// bit, the same attributes with the same types, for the beauty alone and with every AOV layer
// (float32 Z), on a frame whose height is not a multiple of zip's 16-line blocks, with an
// attribute name of 32 characters or more (the "long names" bit) and values across half's range.
TEST(ExrWriter, OwnEncoderReadsBackAsOpenExrsOwnWriter) {
  TempDir dir;
  FrameImage image(37, 35);
  std::uint32_t state = 12345;
  auto next = [&] { return (state = state * 1664525u + 1013904223u) / 4294967296.0f; };
  for (Rgb& c : image.pixels) c = Rgb{1e5f * next() * next() * next(), 3000.0f * next(), next() < 0.1f ? 0.0f : 50.0f * next()};
  image.at(3, 4) = Rgb{1e12f, 1e-3f, 0.0f};
  const Metadata meta = {{"Software", std::string("skyrender test")},
                         {"skyrender:frame", 7},
                         {"skyrender:turbidity", 2.5f},
                         {"skyrender:camera_forward", std::vector<float>{0.0f, 0.6f, -0.8f}},
                         {"skyrender:a_name_of_thirty_two_characters", std::string("long")},
                         {"skyrender:model_identity", std::string()}};
  for (const bool aovs : {false, true}) {
    SCOPED_TRACE(aovs ? "AOV layers" : "beauty alone");
    FrameImage frame = image;
    if (aovs) {
      const std::size_t n = frame.pixels.size();
      frame.aovs.transmittance.assign(n, Rgb{0.5f, 0.25f, 0.125f});
      frame.aovs.inscatter = frame.pixels;
      frame.aovs.object.assign(n, Rgb{10.0f, 20.0f, 30.0f});
      frame.aovs.depth_m.resize(n);
      frame.aovs.hit.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        frame.aovs.depth_m[i] = i % 5 == 0 ? std::numeric_limits<float>::infinity() : 1e6f * next();
        frame.aovs.hit[i] = static_cast<std::uint8_t>(i % 3);
      }
    }
    const fs::path oracle = dir.path / "piz.exr";
    write_exr(oracle.string(), frame, meta, "piz");
    const ExrAsRead expected = read_exr(oracle);
    ASSERT_EQ(expected.channels.size(), aovs ? 14u : 3u);
    for (const auto& [compression, zip_level] : std::vector<std::pair<std::string, int>>{{"zip", 1}, {"zips", 1}, {"none", 1}, {"zip", 6}, {"zips", 2}}) {
      SCOPED_TRACE(compression + " at level " + std::to_string(zip_level));
      const fs::path path = dir.path / (compression + std::to_string(zip_level) + ".exr");
      write_exr(path.string(), frame, meta, compression, zip_level);
      const ExrAsRead got = read_exr(path);
      EXPECT_EQ(got.channels, expected.channels);
      EXPECT_EQ(got.z_channel, expected.z_channel);
      ASSERT_EQ(got.values.size(), expected.values.size());
      EXPECT_EQ(std::memcmp(got.values.data(), expected.values.data(), got.values.size() * sizeof(float)), 0) << "pixel values differ";
      std::map<std::string, std::string> a = expected.attributes, b = got.attributes;
      for (auto* m : {&a, &b}) {
        m->erase("compression");  // differs by design
        m->erase("DateTime");     // OIIO's empty stamp (the piz file only)
      }
      EXPECT_EQ(b, a);
      EXPECT_EQ(got.attributes.at("compression").substr(got.attributes.at("compression").find(' ') + 1), compression);
    }
  }
}

// The ZIP preprocessing, written for the vector registers, against OpenEXR's definition applied
// byte by byte (reorder, then predict in place from the byte before), on odd and even sizes, the
// sizes around a vector's width included, and on bytes of every value.
TEST(ExrWriter, ZipPreprocessIsOpenExrsReorderAndPredictor) {
  std::uint32_t state = 99;
  for (std::size_t n : {0u, 1u, 2u, 3u, 15u, 16u, 17u, 31u, 32u, 33u, 63u, 64u, 65u, 1001u, 30720u}) {
    SCOPED_TRACE(n);
    std::vector<std::uint8_t> raw(n);
    for (auto& b : raw) b = static_cast<std::uint8_t>((state = state * 1664525u + 1013904223u) >> 24);
    std::vector<std::uint8_t> expected(n);
    std::size_t t1 = 0, t2 = (n + 1) / 2;
    for (std::size_t i = 0; i < n; ++i) expected[i % 2 ? t2++ : t1++] = raw[i];
    for (std::size_t i = n; i-- > 1;) expected[i] = static_cast<std::uint8_t>(int(expected[i]) - int(expected[i - 1]) + 128);
    std::vector<std::uint8_t> split(n), got(n);
    zip_preprocess(raw.data(), n, split.data(), got.data());
    EXPECT_EQ(got, expected);
  }
}

// radiance_to_half (eight at a time with F16C where the CPU has it, half_conversion.h) against
// Imath's one-at-a-time half(min(v / 1000, 65504)), on float bit patterns spaced over every
// exponent from 0 to beyond the clamp, both signs, in a count that leaves a tail of seven.
TEST(HalfConversion, GivesImathsBitsForEveryRange) {
  std::vector<float> v;
  for (std::uint32_t bits = 0; bits < 0x4d000000u; bits += 997u)
    for (const std::uint32_t sign : {0u, 0x80000000u}) {
      float f;
      const std::uint32_t b = bits | sign;
      std::memcpy(&f, &b, 4);
      v.push_back(f);
    }
  v.push_back(65504.0f * 1000.0f);
  v.push_back(1e30f);
  while (v.size() % 8 != 7) v.push_back(0.5f);
  std::vector<std::uint16_t> got(v.size());
  radiance_to_half(v.data(), v.size(), got.data());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::uint16_t expected = Imath::half(std::min(v[i] / kExrUnit_cd_m2, 65504.0f)).bits();
    if (got[i] != expected && differ++ < 5) ADD_FAILURE() << v[i] << ": " << got[i] << " instead of " << expected;
  }
  EXPECT_EQ(differ, 0u) << "of " << v.size();
}

TEST(ExrWriter, AFailedWriteLeavesNothing) {
  TempDir dir;
  const fs::path path = dir.path / "no_such_folder" / "frame.exr";
  FrameImage image(2, 2);
  EXPECT_ANY_THROW(write_exr(path.string(), image, {}, "piz"));
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(files_in(dir.path), 0u);
}

TEST(FrameLog, HeaderIsTheContractsAndRowsMergeByFrame) {
  EXPECT_EQ(FrameLog::header(), "frame,raycast_ms,shade_ms,write_ms,total_ms,fps");  // docs/spec/cli.md
  TempDir dir;
  const std::string csv = (dir.path / "fps.csv").string();
  {
    FrameLog log(csv);
    log.add({2, 1.0, 2.0, 3.0, 10.0});
    log.add({0, 1.5, 2.5, 3.5, 20.0});
    log.write();
  }
  FrameLog resumed(csv);  // an earlier run's rows are kept (--resume)
  ASSERT_EQ(resumed.rows().size(), 2u);
  resumed.add({1, 1.0, 1.0, 1.0, 5.0});
  resumed.write();
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, FrameLog::header());
  std::vector<int> frames;
  while (std::getline(in, line)) frames.push_back(std::stoi(line.substr(0, line.find(','))));
  EXPECT_EQ(frames, (std::vector<int>{0, 1, 2}));
  // fps = 1000 / total_ms.
  EXPECT_NE(FrameLog::row({0, 1.0, 1.0, 1.0, 20.0}).find(",50"), std::string::npos) << FrameLog::row({0, 1.0, 1.0, 1.0, 20.0});
}

TEST(RunJson, EscapesStringsAndWritesNonFiniteNumbersAsNull) {
  EXPECT_EQ(json_escape("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
  JsonObject o;
  o.add("nan", std::nan("")).add("inf", std::numeric_limits<double>::infinity()).add("x", 0.5).add("ok", true);
  const std::string s = o.str();
  EXPECT_NE(s.find("\"nan\": null"), std::string::npos) << s;
  EXPECT_NE(s.find("\"inf\": null"), std::string::npos) << s;
  EXPECT_NE(s.find("\"x\": 0.5"), std::string::npos) << s;
  EXPECT_EQ(s.find("nan,"), std::string::npos) << s;
}

}  // namespace
}  // namespace skyrender

namespace skyrender {
namespace {

TEST(PngWriter, RoundTripsPixelsAndMetadataThroughOiio) {
  TempDir dir;
  const int w = 37, h = 11;  // odd sizes: no row padding assumed
  std::vector<std::uint8_t> rgb8(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t i = 0; i < rgb8.size(); ++i) rgb8[i] = static_cast<std::uint8_t>((i * 7919) % 251 + (i % 3));
  const Metadata meta = {{"skyrender:model", std::string("thesis")}, {"skyrender:frame", 12}, {"skyrender:turbidity", 2.5f},
                         {"skyrender:camera_up", std::vector<float>{0.0f, 0.5f, 1.0f}}};
  const fs::path path = dir.path / "frame.png";
  for (const int level : {0, 1, 6}) {
    write_png(path.string(), w, h, rgb8, meta, level);
    EXPECT_EQ(files_in(dir.path), 1u) << "a temporary file was left behind";
    Metadata read_meta;
    const FrameImage back = read_image(path.string(), &read_meta);
    ASSERT_EQ(back.width, w);
    ASSERT_EQ(back.height, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::uint8_t* p = &rgb8[(static_cast<std::size_t>(y) * w + x) * 3];
        // read_image returns 8-bit values as float code / 255.
        ASSERT_EQ(std::lround(back.at(x, y).r * 255.0f), p[0]) << x << "," << y << " level " << level;
        ASSERT_EQ(std::lround(back.at(x, y).g * 255.0f), p[1]);
        ASSERT_EQ(std::lround(back.at(x, y).b * 255.0f), p[2]);
      }
    std::map<std::string, std::string> m;
    for (const MetadataValue& v : read_meta)
      if (const auto* s = std::get_if<std::string>(&v.value)) m[v.name] = *s;
    EXPECT_EQ(m["skyrender:model"], "thesis");
    EXPECT_EQ(m["skyrender:frame"], "12");
    EXPECT_EQ(m["skyrender:turbidity"], "2.500000");
    EXPECT_EQ(m["skyrender:camera_up"], "0.000000 0.500000 1.000000");
  }
  // The same input, the same bytes.
  EXPECT_EQ(encode_png(w, h, rgb8, meta, 1), encode_png(w, h, rgb8, meta, 1));
}

}  // namespace
}  // namespace skyrender
