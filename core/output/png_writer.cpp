// The PNG writer: 8-bit RGB, the SUB filter on every row, one zlib stream, and the metadata as
// tEXt chunks (the chunks OIIO's writer used to emit, less its zero oFFs). Level 1 (the default)
// is the project's fast deflate encoder (deflate_encoder.h): about twice as fast as libdeflate's
// level 1 on a rendered frame, for a file about as large; levels 0 and 2-9 are libdeflate's,
// which at level 1 was itself twice as fast as zlib's (libpng through OIIO) (docs/performance.md,
// "Writing"). The bytes are a function of the pixels, the metadata and the level alone.
#include <libdeflate.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/output/deflate_encoder.h"
#include "core/output/image_writers.h"

namespace skyrender {
namespace {

void put_u32(std::string& out, std::uint32_t v) {
  const char b[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
  out.append(b, 4);
}

void put_chunk(std::string& out, const char type[4], const void* data, std::size_t size) {
  put_u32(out, static_cast<std::uint32_t>(size));
  const std::size_t start = out.size();
  out.append(type, 4);
  out.append(static_cast<const char*>(data), size);
  put_u32(out, libdeflate_crc32(0, out.data() + start, size + 4));
}

void put_chunk(std::string& out, const char type[4], const std::string& data) { put_chunk(out, type, data.data(), data.size()); }

std::string metadata_text(const MetadataValue& m) {
  if (const auto* s = std::get_if<std::string>(&m.value)) return *s;
  if (const auto* i = std::get_if<int>(&m.value)) return std::to_string(*i);
  if (const auto* f = std::get_if<float>(&m.value)) return std::to_string(*f);
  std::string t;
  for (float x : std::get<std::vector<float>>(m.value)) {
    if (!t.empty()) t += ' ';
    t += std::to_string(x);
  }
  return t;
}

// A tEXt chunk: keyword (1-79 Latin-1 characters), a zero, the text (no zero).
void put_text(std::string& out, const std::string& key, std::string text) {
  std::string k = key.substr(0, 79);
  for (char& c : text)
    if (c == '\0') c = ' ';
  if (k.empty() || k.find('\0') != std::string::npos) return;
  put_chunk(out, "tEXt", k + std::string(1, '\0') + text);
}


}  // namespace

std::string encode_png(int width, int height, const std::vector<std::uint8_t>& rgb8, const Metadata& metadata, int compression_level) {
  const std::size_t stride = static_cast<std::size_t>(width) * 3;
  if (width <= 0 || height <= 0 || rgb8.size() != stride * height) throw RunError("PNG: pixel buffer does not match " + std::to_string(width) + "x" + std::to_string(height));
  // Rows with the SUB filter: each byte minus the byte of the pixel to its left.
  std::vector<std::uint8_t> filtered((stride + 1) * height);
  for (int y = 0; y < height; ++y) {
    std::uint8_t* o = &filtered[y * (stride + 1)];
    const std::uint8_t* r = &rgb8[y * stride];
    o[0] = 1;  // SUB
    o[1] = r[0], o[2] = r[1], o[3] = r[2];
    for (std::size_t i = 3; i < stride; ++i) o[1 + i] = static_cast<std::uint8_t>(r[i] - r[i - 3]);
  }
  std::vector<std::uint8_t> idat;
  if (!ZlibCompressor(compression_level).compress(filtered.data(), filtered.size(), idat)) throw RunError("PNG: compression failed");

  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  put_u32(ihdr, static_cast<std::uint32_t>(width));
  put_u32(ihdr, static_cast<std::uint32_t>(height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, adaptive filtering, no interlace
  put_chunk(out, "IHDR", ihdr);
  // sRGB (with the gAMA and cHRM that the PNG specification recommends beside it).
  std::string gama;
  put_u32(gama, 45455);
  put_chunk(out, "gAMA", gama);
  put_chunk(out, "sRGB", std::string(1, '\x03'));
  std::string chrm;
  for (std::uint32_t v : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u}) put_u32(chrm, v);
  put_chunk(out, "cHRM", chrm);
  put_text(out, "oiio:ColorSpace", "sRGB");
  for (const MetadataValue& m : metadata) put_text(out, m.name, metadata_text(m));
  put_chunk(out, "IDAT", idat.data(), idat.size());
  put_chunk(out, "IEND", nullptr, 0);
  return out;
}

void write_png(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb8, const Metadata& metadata,
               int compression_level) {
  write_file_atomically(path, encode_png(width, height, rgb8, metadata, compression_level));
}

}  // namespace skyrender
