#pragma once
// DisplayEncoder: scene-linear frames to 8-bit display values through OpenColorIO.
//   display = OCIO(display, view)( L * exposure_scale ),  exposure_scale = 1 / (1.2 * 2^ev100)
// then clamped to [0, 1] and quantized by round-to-nearest (no dither: deterministic bytes).
//
// Two paths, the same contract:
//  * exact: every pixel through OCIO's CPU processor (encode_exact). OCIO evaluates the ACES
//    output transform at ~200-450 ns a pixel on the project's machine (the optimised CPU processor
//    and an F32 -> UINT8 processor are within 20 % of it, measured, docs/performance.md): 0.2-0.4 s
//    of CPU a 1280x720 frame.
//  * table (encode, the default when it passes its check): an 85^3 RGB table (9.8 MB, four
//    floats a node) of the same OCIO processor, evaluated once at construction, over a shaper
//    that is the float's own bit pattern (a piecewise-linear log2 with a node every quarter
//    octave: cheap, monotone, exact to invert), read by tetrahedral interpolation of
//    sRGB-decoded (or, if closer, plain) outputs, eight pixels at a time where the build has
//    AVX2 (display_table_lanes.h; the same bytes).
//    Inputs outside the table's domain (a channel above kTableMax, below 0, or not finite) and
//    the cells whose centre misses OCIO by more than half a code take the exact path. At
//    construction the table is checked against OCIO at points between its nodes (deterministic,
//    32768 of them); it is used only if no 8-bit code differs by more than kMaxTableCodeError
//    there, otherwise every pixel goes the exact way.
// The OCIO CPU processor is single-threaded (docs/spec/dependencies.md), so rows are split across
// TBB threads; each row is independent, so the bytes do not depend on the thread count.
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

  // The table path where it passed its check, else the exact one.
  void encode(const FrameImage& image, double exposure_scale, std::vector<std::uint8_t>& rgb8) const;
  // The table path one pixel at a time: the same bytes as encode(), whose eight-lane look-up
  // (display_table_lanes.h) it checks in the tests.
  void encode_one_at_a_time(const FrameImage& image, double exposure_scale, std::vector<std::uint8_t>& rgb8) const;
  // Every pixel through OCIO.
  void encode_exact(const FrameImage& image, double exposure_scale, std::vector<std::uint8_t>& rgb8) const;

  // Whether encode() uses the table, and the worst 8-bit code difference to OCIO its check found.
  bool uses_table() const;
  double table_check_max_code_error() const;
  // The fraction of the table's cells whose pixels take the exact path.
  double table_exact_cell_fraction() const;

  static double exposure_scale_for_ev100(double ev100);

  // The table's domain per channel: display-linear [0, kTableMax]; nodes at 0 and then every
  // 1 / kNodesPerOctave octave of x + kTableMin from kTableMin to kTableMax.
  static constexpr int kLog2Min = -14, kLog2Max = 7, kNodesPerOctave = 4;
  static constexpr int kTableSize = (kLog2Max - kLog2Min) * kNodesPerOctave + 1;  // nodes per axis
  static constexpr float kTableMin = 1.0f / (1 << -kLog2Min);
  static constexpr float kTableMax = static_cast<float>(1 << kLog2Max) - kTableMin;
  static constexpr double kMaxTableCodeError = 3.0;

 private:
  void encode_table(const FrameImage& image, double exposure_scale, std::vector<std::uint8_t>& rgb8, bool lanes) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyrender
