#include "core/output/exr_encoder.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <optional>

#include "core/common/error.h"
#include "core/output/deflate_encoder.h"

namespace skyrender {
namespace {

// Little-endian values (the file's byte order; x86 and ARM Linux are little-endian, the static
// assert below says so).
template <class T>
void put(std::string& out, T v) {
  static_assert(sizeof(T) <= 8);
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the EXR encoder writes the host's byte order");

void put_attribute(std::string& out, const ExrAttribute& a) {
  out += a.name;
  out += '\0';
  out += a.type;
  out += '\0';
  put(out, static_cast<std::int32_t>(a.value.size()));
  out += a.value;
}

std::string box2i(int x_max, int y_max) {
  std::string v;
  for (std::int32_t x : {0, 0, x_max, y_max}) put(v, x);
  return v;
}

// The channel list: name, pixel type, pLinear 0, three reserved bytes, x and y sampling 1; a zero
// byte after the last.
std::string chlist(const std::vector<ExrChannel>& sorted) {
  std::string v;
  for (const ExrChannel& c : sorted) {
    v += c.name;
    v += '\0';
    put(v, static_cast<std::int32_t>(c.type));
    v.append(4, '\0');
    put(v, std::int32_t{1});
    put(v, std::int32_t{1});
  }
  v += '\0';
  return v;
}

int lines_per_block(ExrCompression c) { return c == ExrCompression::kZip ? 16 : 1; }

// The values of one channel across a line, from interleaved pixels `pixel_bytes` apart; a fixed
// size per call so that each copy is one load and one store.
template <std::size_t kSize>
std::uint8_t* copy_channel(const std::uint8_t* in, std::size_t pixel_bytes, int width, std::uint8_t* out) {
  for (int x = 0; x < width; ++x, in += pixel_bytes, out += kSize) std::memcpy(out, in, kSize);
  return out;
}

}  // namespace

void zip_preprocess(const std::uint8_t* raw, std::size_t n, std::uint8_t* split, std::uint8_t* out) {
  // The reordering: even-indexed bytes to the first half, odd-indexed to the second (written as
  // 16-bit words so that the compiler keeps it on vector registers).
  const std::size_t half = (n + 1) / 2, pairs = n / 2;
  std::uint8_t* __restrict t1 = split;
  std::uint8_t* __restrict t2 = split + half;
  for (std::size_t i = 0; i < pairs; ++i) {
    std::uint16_t w;
    std::memcpy(&w, raw + 2 * i, 2);
    t1[i] = static_cast<std::uint8_t>(w);
    t2[i] = static_cast<std::uint8_t>(w >> 8);
  }
  if (n % 2) t1[pairs] = raw[n - 1];
  // The predictor, from the reordered bytes (a second buffer: no loop-carried dependence).
  if (n > 0) out[0] = split[0];
  const std::uint8_t* __restrict t = split;
  std::uint8_t* __restrict o = out;
  for (std::size_t i = 1; i < n; ++i) o[i] = static_cast<std::uint8_t>(t[i] - t[i - 1] + 128);
}

ExrAttribute exr_string(const std::string& name, const std::string& text) { return {name, "string", text}; }
ExrAttribute exr_int(const std::string& name, int v) {
  ExrAttribute a{name, "int", {}};
  put(a.value, static_cast<std::int32_t>(v));
  return a;
}
ExrAttribute exr_float(const std::string& name, float v) {
  ExrAttribute a{name, "float", {}};
  put(a.value, v);
  return a;
}
ExrAttribute exr_floats(const std::string& name, const std::vector<float>& v) {
  ExrAttribute a{name, v.size() == 2 ? "v2f" : (v.size() == 3 ? "v3f" : "floatvector"), {}};
  for (float x : v) put(a.value, x);
  return a;
}

std::string encode_exr(int width, int height, const std::vector<ExrChannel>& channels, const std::vector<std::uint8_t>& pixels,
                       const std::vector<ExrAttribute>& attributes, ExrCompression compression, int zip_level) {
  std::size_t pixel_bytes = 0;
  for (const ExrChannel& c : channels) pixel_bytes += c.bytes();
  if (width <= 0 || height <= 0 || channels.empty() || pixels.size() != pixel_bytes * width * height)
    throw RunError("EXR: pixel buffer does not match " + std::to_string(width) + "x" + std::to_string(height) + " with " +
                   std::to_string(channels.size()) + " channel(s)");

  // The file's channel order (sorted by name) and where each channel sits in an input pixel.
  std::vector<std::size_t> order(channels.size());
  std::vector<std::size_t> offset(channels.size());
  for (std::size_t c = 0, at = 0; c < channels.size(); ++c) {
    order[c] = c;
    offset[c] = at;
    at += channels[c].bytes();
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return channels[a].name < channels[b].name; });
  std::vector<ExrChannel> sorted;
  for (std::size_t c : order) sorted.push_back(channels[c]);

  // The header: the required attributes and the caller's, sorted by name (a later one of the same
  // name replaces an earlier one). Names of 32 characters or more set the "long names" bit.
  std::map<std::string, ExrAttribute> header;
  for (const ExrAttribute& a : attributes) header[a.name] = a;
  header["channels"] = {"channels", "chlist", chlist(sorted)};
  header["compression"] = {"compression", "compression", std::string(1, static_cast<char>(compression))};
  header["dataWindow"] = {"dataWindow", "box2i", box2i(width - 1, height - 1)};
  header["displayWindow"] = {"displayWindow", "box2i", box2i(width - 1, height - 1)};
  header["lineOrder"] = {"lineOrder", "lineOrder", std::string(1, '\0')};  // increasing y
  header["pixelAspectRatio"] = exr_float("pixelAspectRatio", 1.0f);
  header["screenWindowCenter"] = exr_floats("screenWindowCenter", {0.0f, 0.0f});
  header["screenWindowWidth"] = exr_float("screenWindowWidth", 1.0f);
  bool long_names = false;
  for (const auto& [name, a] : header) long_names |= name.size() >= 32 || a.type.size() >= 32;
  for (const ExrChannel& c : sorted) long_names |= c.name.size() >= 32;

  std::string out;
  put(out, std::int32_t{20000630});                          // magic
  put(out, static_cast<std::int32_t>(2 | (long_names ? 0x400 : 0)));  // version 2, scanline, single part
  for (const auto& [name, a] : header) put_attribute(out, a);
  out += '\0';

  // The offset table, then the blocks: y of the first line, the data's size, the data.
  const int lines = lines_per_block(compression);
  const int blocks = (height + lines - 1) / lines;
  const std::size_t table_at = out.size();
  out.append(static_cast<std::size_t>(blocks) * 8, '\0');
  // Room for the blocks (their headers and raw data; a guess of a quarter of that compressed).
  const std::size_t raw_total = pixels.size() + 8 * static_cast<std::size_t>(blocks);
  out.reserve(out.size() + (compression == ExrCompression::kNone ? raw_total : raw_total / 4));
  const bool compress = compression != ExrCompression::kNone;
  std::optional<ZlibCompressor> compressor;
  if (compress) compressor.emplace(zip_level);
  const std::size_t line_bytes = pixel_bytes * width;
  std::vector<std::uint8_t> raw(line_bytes * lines), split(raw.size()), predicted(raw.size()), packed;
  for (int b = 0; b < blocks; ++b) {
    const int y0 = b * lines, y1 = std::min(height, y0 + lines);
    // Each line: every channel's values across the line, channel after channel.
    std::uint8_t* o = raw.data();
    for (int y = y0; y < y1; ++y) {
      const std::uint8_t* line = pixels.data() + static_cast<std::size_t>(y) * line_bytes;
      for (std::size_t k = 0; k < sorted.size(); ++k) {
        const std::size_t c = order[k];
        const std::uint8_t* in = line + offset[c];
        o = channels[c].bytes() == 2 ? copy_channel<2>(in, pixel_bytes, width, o) : copy_channel<4>(in, pixel_bytes, width, o);
      }
    }
    const std::size_t raw_size = static_cast<std::size_t>(o - raw.data());
    const std::uint8_t* data = raw.data();
    std::size_t data_size = raw_size;
    if (compress) {
      zip_preprocess(raw.data(), raw_size, split.data(), predicted.data());
      packed.clear();
      // A block that does not shrink (or could not be compressed) is stored raw (the reader tells
      // them apart by the size).
      if (compressor->compress(predicted.data(), raw_size, packed) && packed.size() < raw_size) data = packed.data(), data_size = packed.size();
    }
    const std::uint64_t at = out.size();
    std::memcpy(out.data() + table_at + 8 * static_cast<std::size_t>(b), &at, 8);
    put(out, static_cast<std::int32_t>(y0));
    put(out, static_cast<std::int32_t>(data_size));
    out.append(reinterpret_cast<const char*>(data), data_size);
  }
  return out;
}

}  // namespace skyrender
