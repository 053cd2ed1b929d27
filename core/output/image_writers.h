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
inline constexpr float kExrHalfMax = 65504.0f;  // the largest finite half: where EXR values clamp

// compression: "zip" (the default: deflate on 16-line blocks, exr_encoder.h), "zips", "none"
// (also ours), "piz", "rle", "dwaa", "b44" (through OIIO); zip_level, for zip and zips: 1, the
// fast encoder (deflate_encoder.h), 2-9 libdeflate's levels
// (docs/performance.md, "Writing": time and size of each on a rendered frame).
void write_exr(const std::string& path, const FrameImage& image, const Metadata& metadata, const std::string& compression,
               int zip_level = 1);

// rgb8: width * height * 3 bytes. The SUB filter; at `compression_level` 1 (the default) the fast
// encoder (deflate_encoder.h), otherwise libdeflate at that level (0-12; docs/performance.md,
// "Writing"); the metadata as tEXt chunks (png_writer.cpp).
std::string encode_png(int width, int height, const std::vector<std::uint8_t>& rgb8, const Metadata& metadata, int compression_level);
void write_png(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb8,
               const Metadata& metadata, int compression_level);

// Reads an image (EXR/PNG/...) as float RGB; throws InputError naming the file.
FrameImage read_image(const std::string& path, Metadata* metadata = nullptr);

}  // namespace skyrender
