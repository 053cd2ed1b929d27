#include "core/render/frame_writer.h"

#include <utility>
#include <vector>

#include "core/common/stopwatch.h"
#include "core/output/image_writers.h"

namespace skyrender {

FrameWriter::FrameWriter(const OutputSettings& output, const DisplayEncoder* encoder, double exposure_scale, std::string display_view)
    : output_(output), encoder_(encoder), exposure_scale_(exposure_scale), display_view_(std::move(display_view)) {}

FrameWriter::~FrameWriter() {
  // Never leave a write running past the writer's life; its error, if any, was or is lost with
  // the exception that unwinds us.
  if (pending_.valid()) pending_.wait();
}

WriteDone FrameWriter::write(const FrameFiles& files, const Metadata& metadata) {
  const auto t0 = Stopwatch::Clock::now();
  if (!files.exr.empty()) write_exr(files.exr.string(), buffer_, metadata, output_.exr_compression);
  if (!files.png.empty() && encoder_) {
    std::vector<std::uint8_t> rgb8;
    encoder_->encode(buffer_, exposure_scale_, rgb8);
    Metadata png_meta = metadata;
    png_meta.push_back({"skyrender:display_view", display_view_});
    write_png(files.png.string(), buffer_.width, buffer_.height, rgb8, png_meta, output_.png_compression_level);
  }
  const auto t1 = Stopwatch::Clock::now();
  return {files.frame, Stopwatch::ms_between(t0, t1), t1};
}

std::optional<WriteDone> FrameWriter::wait() {
  if (!pending_.valid()) return std::nullopt;
  return pending_.get();
}

std::optional<WriteDone> FrameWriter::submit(const FrameFiles& files, FrameImage& image, Metadata metadata) {
  std::optional<WriteDone> done = wait();
  std::swap(buffer_, image);
  // The first submit gets back the writer's empty buffer: the caller's next frame needs the same
  // size and the same AOV layers.
  if (image.width != buffer_.width || image.height != buffer_.height || image.aovs.any() != buffer_.aovs.any())
    image = FrameImage::like(buffer_);
  pending_ = std::async(std::launch::async, [this, files, meta = std::move(metadata)] { return write(files, meta); });
  return done;
}

}  // namespace skyrender
