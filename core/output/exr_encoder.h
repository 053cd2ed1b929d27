#pragma once
// The EXR encoder of the frames: a single-part scanline OpenEXR file (version 2), uncompressed
// or ZIP-compressed (the OpenEXR byte reordering and delta predictor, then one zlib stream per
// block from the project's deflate encoder, deflate_encoder.h), from pixels already in the file's
// channel formats. Why our own: OIIO 2.4 with OpenEXR 3.1 spent 43 ms of CPU on a 1280x720 half
// RGB frame with zip at zlib level 1, and 25 ms with no compression at all (its copies through
// the frame buffer); this encoder 26-30 and 8-9 ms (docs/performance.md, "Writing"). The file
// format is small and fixed (openexr.com, "OpenEXR File Layout"). Other compressions (piz, rle,
// dwaa, b44) stay with OIIO (image_writers.cpp). The bytes are a function of the pixels, the
// attributes and the compression.
#include <cstdint>
#include <string>
#include <vector>

namespace skyrender {

enum class ExrPixelType : int { kHalf = 1, kFloat = 2 };  // the file's codes

struct ExrChannel {
  std::string name;
  ExrPixelType type = ExrPixelType::kHalf;
  int bytes() const { return type == ExrPixelType::kHalf ? 2 : 4; }
};

// A header attribute: its name, its OpenEXR type name ("string", "int", "float", "v3f", ...) and
// its value's bytes in the file (little-endian).
struct ExrAttribute {
  std::string name, type, value;
};
ExrAttribute exr_string(const std::string& name, const std::string& text);
ExrAttribute exr_int(const std::string& name, int v);
ExrAttribute exr_float(const std::string& name, float v);
// Float vectors: 2 -> v2f, 3 -> v3f, otherwise floatvector (OIIO's choice for such arrays).
ExrAttribute exr_floats(const std::string& name, const std::vector<float>& v);

enum class ExrCompression : int { kNone = 0, kZips = 2, kZip = 3 };  // the file's codes

// pixels: width * height pixels, each the channels' values in the order of `channels`
// (interleaved, little-endian, half or float32). The file stores the channels sorted by name
// and the attributes sorted by name (as OpenEXR's own writer does); a later attribute of the
// same name replaces an earlier one. Throws RunError on sizes that do not match.
// OpenEXR's preprocessing of a ZIP block's `n` raw bytes into `out` (`split`: n bytes of scratch):
// the even-indexed bytes, then the odd ones (the low and high bytes of the halves apart), then each
// byte but the first replaced by its difference from the one before plus 128, modulo 256.
void zip_preprocess(const std::uint8_t* raw, std::size_t n, std::uint8_t* split, std::uint8_t* out);

// zip_level (zip and zips): 1, the fast encoder (deflate_encoder.h); 2-12, libdeflate at that level.
std::string encode_exr(int width, int height, const std::vector<ExrChannel>& channels, const std::vector<std::uint8_t>& pixels,
                       const std::vector<ExrAttribute>& attributes, ExrCompression compression, int zip_level = 1);

}  // namespace skyrender
