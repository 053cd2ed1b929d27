#pragma once
// FrameWriter: writes finished frames (EXR, and PNG through the DisplayEncoder) on a background
// thread, so that encoding and compression of frame k overlap the ray casting and shading of
// frame k+1. One write is in flight at a time: submit() first waits for the previous one (two
// image buffers in all). A write's exception is rethrown by the next submit() or wait().
#include <chrono>
#include <filesystem>
#include <future>
#include <optional>
#include <string>

#include "core/scene/scene.h"
#include "core/output/display_encoder.h"
#include "core/output/frame_image.h"

namespace skyrender {

struct FrameFiles {
  int frame = 0;
  std::filesystem::path exr, png;  // empty: not written
};

struct WriteDone {
  int frame = 0;
  double write_ms = 0.0;  // encoding and file writes on the writer thread
  std::chrono::steady_clock::time_point finished;
};

class FrameWriter {
 public:
  FrameWriter(const OutputSettings& output, const DisplayEncoder* encoder, double exposure_scale, std::string display_view);
  ~FrameWriter();

  // Waits for the write in flight (returned), then starts writing `image` (swapped with the
  // writer's buffer: the caller gets back a buffer of the same size to render the next frame into).
  std::optional<WriteDone> submit(const FrameFiles& files, FrameImage& image, Metadata metadata);
  // Waits for the write in flight, if any.
  std::optional<WriteDone> wait();

 private:
  WriteDone write(const FrameFiles& files, const Metadata& metadata);

  OutputSettings output_;
  const DisplayEncoder* encoder_;
  double exposure_scale_;
  std::string display_view_;
  FrameImage buffer_;
  std::future<WriteDone> pending_;
};

}  // namespace skyrender
