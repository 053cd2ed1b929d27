#pragma once
// Writers of frames: EXR (half float, scene-linear, metadata) and PNG (8-bit sRGB display values
// from the DisplayEncoder). Both write atomically (temporary name in the same folder, then rename).
#include <cstdint>
#include <string>
#include <vector>

#include "core/output/frame_image.h"

namespace skyrender {

// EXR pixel values are radiance in kcd m^-2 (1.0 = 1000 cd m^-2, luminance-scaled linear Rec.709):
// half floats reach 65504, and skies near the sun exceed 65504 cd m^-2 while twilight skies fall to
// 1 cd m^-2; kcd m^-2 keeps both within half's normal range. Values beyond the half range are
// clamped to it (never Inf). The header says so ("skyrender:units", "skyrender:to_cd_m2").
inline constexpr float kExrUnit_cd_m2 = 1000.0f;

// compression: "piz" (docs/spec/dependencies.md: about 90 ms at 1080p), "zip" (165 ms), "none", ...
void write_exr(const std::string& path, const FrameImage& image, const Metadata& metadata, const std::string& compression);

// rgb8: width * height * 3 bytes. Level 1 with the SUB filter (docs/spec/dependencies.md: 72 ms against 560 ms at
// OIIO's defaults, for a file about 28 % bigger).
void write_png(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb8,
               const Metadata& metadata, int compression_level);

// Reads an image (EXR/PNG/...) as float RGB; throws InputError naming the file.
FrameImage read_image(const std::string& path, Metadata* metadata = nullptr);

}  // namespace skyrender
