// core/render/frame_writer: the bounded queue of writes. The files written with several frames
// in flight and two or eight workers are byte for byte those of one frame at a time on one worker; frames
// land in submission order; the caller always gets back a buffer of the frame's size; an error
// of a write reaches the caller.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/render/frame_writer.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

FrameImage frame(int k) {
  FrameImage image(96, 54);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      image.at(x, y) = Rgb(50.0f * (x + k), 3000.0f + 40.0f * y, 10.0f * ((x * y + k) % 97));
  return image;
}

// Writes `frames` frames into `dir` with the given queue; returns the frames in landing order.
std::vector<int> write_all(const fs::path& dir, int frames, int depth, int workers) {
  fs::create_directories(dir);
  OutputSettings output;
  const DisplayEncoder encoder("", "sRGB", "Tone-mapped");
  std::vector<int> landed;
  FrameWriter writer(output, &encoder, DisplayEncoder::exposure_scale_for_ev100(12), "sRGB / Tone-mapped", depth, workers);
  FrameImage image(96, 54);
  for (int k = 0; k < frames; ++k) {
    image = frame(k);
    FrameFiles files{k, dir / ("f" + std::to_string(k) + ".exr"), dir / ("f" + std::to_string(k) + ".png")};
    for (const WriteDone& d : writer.submit(files, image, {{"skyrender:frame", k}})) landed.push_back(d.frame);
    EXPECT_EQ(image.width, 96);
    EXPECT_EQ(image.height, 54);
    EXPECT_EQ(image.pixels.size(), 96u * 54u);
  }
  for (const WriteDone& d : writer.wait()) landed.push_back(d.frame);
  return landed;
}

TEST(FrameWriter, QueuedWritesAreTheSerialBytesAndLandInOrder) {
  const fs::path root = fs::temp_directory_path() / ("skyrender_frame_writer_" + std::to_string(::getpid()));
  constexpr int kFrames = 7;
  const std::vector<int> serial = write_all(root / "serial", kFrames, 1, 1);
  const std::vector<int> queued = write_all(root / "queued", kFrames, 3, 2);
  // What a 16-thread render uses (FrameWriter::workers_for, depth_for): 8 workers, 6 frames in flight.
  const std::vector<int> wide = write_all(root / "wide", kFrames, 6, 8);
  std::vector<int> in_order(kFrames);
  for (int k = 0; k < kFrames; ++k) in_order[k] = k;
  EXPECT_EQ(serial, in_order);
  EXPECT_EQ(queued, in_order);
  EXPECT_EQ(wide, in_order);
  for (int k = 0; k < kFrames; ++k)
    for (const char* ext : {".exr", ".png"}) {
      const std::string name = "f" + std::to_string(k) + ext;
      const std::string a = bytes_of(root / "serial" / name);
      EXPECT_FALSE(a.empty()) << name;
      for (const char* other : {"queued", "wide"})
        EXPECT_TRUE(a == bytes_of(root / other / name)) << name << " differs between the serial and the " << other << " writer";
    }
  fs::remove_all(root);
}

TEST(FrameWriter, AFailedWriteIsRethrown) {
  OutputSettings output;
  FrameWriter writer(output, nullptr, 1.0, "", 2, 2);
  FrameImage image = frame(0);
  FrameFiles files{0, fs::temp_directory_path() / "skyrender_no_such_folder" / "x" / "f.exr", {}};
  EXPECT_ANY_THROW({
    writer.submit(files, image, {});
    writer.wait();
  });
}

}  // namespace
}  // namespace skyrender
