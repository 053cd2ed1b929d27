#pragma once
// DisplayEncoder: scene-linear frames to 8-bit display values through OpenColorIO.
//   display = OCIO(display, view)( L * exposure_scale ),  exposure_scale = 1 / (1.2 * 2^ev100)
// then clamped to [0, 1] and quantized by round-to-nearest (no dither: deterministic bytes).
// The OCIO CPU processor is single-threaded (docs/spec/dependencies.md), so rows are split across TBB threads;
// each row is independent, so the bytes do not depend on the thread count.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/output/frame_image.h"

namespace skyrender {

// The config shipped in configs/ocio/config.ocio, embedded at build time.
const std::string& embedded_ocio_config();

class DisplayEncoder {
 public:
  // config_file empty: the embedded config. Throws InputError naming the config (and listing the
  // displays or views) when the display or view does not exist.
  DisplayEncoder(const std::string& config_file, const std::string& display, const std::string& view);
  ~DisplayEncoder();

  void encode(const FrameImage& image, double exposure_scale, std::vector<std::uint8_t>& rgb8) const;

  static double exposure_scale_for_ev100(double ev100);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyrender
