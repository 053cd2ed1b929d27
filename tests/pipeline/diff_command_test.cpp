// `skyrender diff` as scripts meet it (docs/spec/cli.md): one summary line, exit 0 within the thresholds,
// 1 beyond, 2 on bad input with nothing written; the false-colour image; EXR display values are
// exactly what the renderer's PNG shows.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <filesystem>

#include "tests/pipeline/pipeline_test_support.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;
using namespace pipeline_test;

fs::path golden(const std::string& scene_model_ext) { return source_tests_dir("golden") / "frames" / scene_model_ext; }

// A copy of `from` (keeping its metadata) with pixel values changed by `edit(x, y, channel, value)`.
template <class Edit>
void write_edited(const fs::path& from, const fs::path& to, Edit edit) {
  OIIO::ImageBuf buf(from.string());
  ASSERT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << buf.geterror();
  for (OIIO::ImageBuf::Iterator<float> it(buf); !it.done(); ++it)
    for (int c = 0; c < 3; ++c) it[c] = edit(it.x(), it.y(), c, it[c]);
  ASSERT_TRUE(buf.write(to.string())) << buf.geterror();
}

double field_after(const std::string& line, const std::string& key) {
  const auto pos = line.find(key);
  return pos == std::string::npos ? std::nan("") : std::strtod(line.c_str() + pos + key.size(), nullptr);
}

TEST(DiffCommand, IdenticalFramesPassWithOneSummaryLine) {
  for (const char* file : {"low_sun/nielsen.exr", "low_sun/nielsen.png"}) {
    const CommandResult r = run_skyrender({"diff", golden(file).string(), golden(file).string()});
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
    EXPECT_EQ(field_after(r.out, "DE2000 mean "), 0.0) << r.out;
    EXPECT_EQ(field_after(r.out, "max "), 0.0) << r.out;
  }
}

TEST(DiffCommand, ABrighterFrameFailsTheColourThreshold) {
  TempDir dir("diff_bright");
  for (const char* ext : {".exr", ".png"}) {
    const fs::path edited = dir.path() / (std::string("bright") + ext);
    const float ceiling = std::string(ext) == ".png" ? 1.0f : 1e9f;
    write_edited(golden(std::string("noon/nielsen") + ext), edited, [ceiling](int, int, int, float v) { return std::min(v * 1.3f, ceiling); });
    const CommandResult r = run_skyrender({"diff", golden(std::string("noon/nielsen") + ext).string(), edited.string()});
    EXPECT_EQ(r.exit_code, 1) << ext << ": " << r.out << r.err;
    EXPECT_NE(r.out.find("FAIL (mean DE2000"), std::string::npos) << r.out;
    EXPECT_GT(field_after(r.out, "DE2000 mean "), 1.0) << r.out;
    // A generous colour threshold passes the same pair.
    const CommandResult loose = run_skyrender({"diff", golden(std::string("noon/nielsen") + ext).string(), edited.string(), "--max-mean-de2000", "100"});
    EXPECT_EQ(loose.exit_code, 0) << loose.out << loose.err;
  }
}

TEST(DiffCommand, AbsoluteAndRelativeThresholdsOnHdrValues) {
  // One value 0.5 % brighter: beyond an absolute 1e-6 kcd/m^2 but within 1 % of its magnitude.
  TempDir dir("diff_rel");
  const fs::path a = golden("high_altitude/nielsen.exr");
  const fs::path b = dir.path() / "one_value.exr";
  write_edited(a, b, [](int x, int y, int c, float v) { return x == 40 && y == 10 && c == 2 ? v * 1.005f : v; });
  const CommandResult strict = run_skyrender({"diff", a.string(), b.string(), "--max-abs", "1e-6", "--max-rel", "1e-4"});
  EXPECT_EQ(strict.exit_code, 1) << strict.out << strict.err;
  EXPECT_NE(strict.out.find("1 of 15552 values beyond"), std::string::npos) << strict.out;
  EXPECT_NE(strict.out.find("at (40,10) channel 2"), std::string::npos) << strict.out;
  const CommandResult relative = run_skyrender({"diff", a.string(), b.string(), "--max-abs", "1e-6", "--max-rel", "0.01"});
  EXPECT_EQ(relative.exit_code, 0) << relative.out << relative.err;
  EXPECT_NE(relative.out.find("0 of 15552 values beyond"), std::string::npos) << relative.out;
}

TEST(DiffCommand, ExrDisplayValuesAreTheRenderersPng) {
  // Two models of one scene: the colour difference of their EXRs (through the embedded OCIO
  // config's default view at the stored exposure) is that of the PNGs the renderer wrote.
  const CommandResult exr = run_skyrender({"diff", golden("low_sun/nielsen.exr").string(), golden("low_sun/hoffman-preetham.exr").string(), "--max-mean-de2000", "100"});
  const CommandResult png = run_skyrender({"diff", golden("low_sun/nielsen.png").string(), golden("low_sun/hoffman-preetham.png").string(), "--max-mean-de2000", "100"});
  ASSERT_EQ(exr.exit_code, 0) << exr.out << exr.err;
  ASSERT_EQ(png.exit_code, 0) << png.out << png.err;
  const double de_exr = field_after(exr.out, "DE2000 mean "), de_png = field_after(png.out, "DE2000 mean ");
  EXPECT_GT(de_exr, 0.5);  // the models do differ
  EXPECT_NEAR(de_exr, de_png, 1e-3 * de_png) << exr.out << "\n" << png.out;
  EXPECT_NEAR(field_after(exr.out, " p95 "), field_after(png.out, " p95 "), 1e-3 * field_after(png.out, " p95 "));
}

TEST(DiffCommand, FalseColourImageMarksTheDifferingPixels) {
  TempDir dir("diff_out");
  const fs::path a = golden("noon/nielsen.png");
  const fs::path b = dir.path() / "patch.png";
  write_edited(a, b, [](int x, int y, int, float v) { return x >= 10 && x < 20 && y >= 5 && y < 9 ? 1.0f - v : v; });
  const fs::path out = dir.path() / "diff.exr";
  const CommandResult r = run_skyrender({"diff", a.string(), b.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;  // 40 of 5184 pixels: the mean stays small
  ASSERT_TRUE(fs::exists(out)) << r.err;
  OIIO::ImageBuf img(out.string());
  ASSERT_TRUE(img.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  ASSERT_EQ(img.spec().nchannels, 4);
  EXPECT_EQ(img.spec().channelnames[3], "de2000");
  float p[4];
  img.getpixel(15, 7, p);
  EXPECT_GT(p[3], 5.0f);
  img.getpixel(50, 30, p);
  EXPECT_EQ(p[0] + p[1] + p[2] + p[3], 0.0f);
  EXPECT_EQ(files_below(dir.path()), (std::vector<std::string>{"diff.exr", "patch.png"}));  // no temporary left
  const CommandResult png_out = run_skyrender({"diff", a.string(), b.string(), "--out", dir / "diff.png"});
  EXPECT_EQ(png_out.exit_code, 0) << png_out.err;
  EXPECT_TRUE(fs::exists(dir / "diff.png"));
}

TEST(DiffCommand, BadInputExitsTwoNamingTheCauseAndWritesNothing) {
  TempDir dir("diff_bad");
  const fs::path small = dir.path() / "small.exr";
  {
    OIIO::ImageBuf src(golden("noon/nielsen.exr").string());
    OIIO::ImageBuf half = OIIO::ImageBufAlgo::resize(src, "", 0.0f, OIIO::ROI(0, 48, 0, 27, 0, 1, 0, 3));
    ASSERT_TRUE(half.write(small.string()));
  }
  const fs::path out = dir.path() / "diff.exr";
  struct Case {
    std::vector<std::string> args;
    std::vector<std::string> fragments;
  };
  const std::vector<Case> cases = {
      {{golden("noon/nielsen.exr").string(), small.string()}, {"96x54", "48x27", "different sizes", "small.exr"}},
      {{golden("noon/nielsen.exr").string(), dir / "missing.exr"}, {"missing.exr", "no such image file"}},
      {{golden("noon/nielsen.exr").string(), golden("noon/nielsen.png").string()}, {"nielsen.png is PNG", "compare EXR with EXR"}},
      {{golden("noon/nielsen.exr").string(), golden("noon/nielsen.exr").string(), "--max-mean-de2000", "-1"}, {"--max-mean-de2000"}},
      {{golden("noon/nielsen.exr").string(), golden("noon/nielsen.exr").string(), "--max-rel", "nan"}, {"--max-rel"}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"diff"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    args.insert(args.end(), {"--out", out.string()});
    const CommandResult r = run_skyrender(args);
    EXPECT_EQ(r.exit_code, 2) << c.args[1] << ": " << r.out << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const auto& f : c.fragments) EXPECT_NE(r.err.find(f), std::string::npos) << f << " in: " << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  EXPECT_EQ(files_below(dir.path()), std::vector<std::string>{"small.exr"});
}

}  // namespace
}  // namespace skyrender
