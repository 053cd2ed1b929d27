#pragma once
// A fast zlib stream encoder (RFC 1950 around RFC 1951 deflate) for the frames' PNG rows and EXR
// blocks. Matches are looked for at two distances only, 1 (runs of one value) and 3 (a pixel's
// three bytes in the PNG's SUB-filtered rows; the EXR's predicted bytes have them too), sixteen
// positions at a time with SSE2, greedily; each 64 KiB of input is one dynamic-Huffman block (or
// stored, where that is smaller), code lengths limited to 15; the literals are coded straight
// from the input, three to a 64-bit write.
// Why not libdeflate's level 1: its hash search costs 25-28 ms of CPU on an EXR frame of the demo
// and 10-12 ms on its PNG, most of a frame's writing, which on two cores the renderer pays for.
// This encoder takes less than half that; the PNGs come out about as large, the EXRs 17-42 %
// larger (docs/performance.md, "Writing", has the times and sizes; libdeflate's levels stay
// available: the scenes' png_compression_level and exr_zip_level). Any inflater reads the
// stream (the tests inflate with libdeflate); the bytes are a function of the input alone.
#include <cstddef>
#include <cstdint>
#include <vector>

struct libdeflate_compressor;  // libdeflate.h

namespace skyrender {

// Appends the zlib stream of in[0..n) to `out`.
void zlib_compress_fast(const std::uint8_t* in, std::size_t n, std::vector<std::uint8_t>& out);

// The writers' zlib streams at a compression level (the scenes' png_compression_level and
// exr_zip_level): 1, zlib_compress_fast; any other, libdeflate at that level (clamped to 0-12;
// 0 stores), whose state is allocated once and reused by every call. One per thread.
class ZlibCompressor {
 public:
  explicit ZlibCompressor(int level);  // throws RunError when libdeflate cannot allocate
  ~ZlibCompressor();
  ZlibCompressor(const ZlibCompressor&) = delete;
  ZlibCompressor& operator=(const ZlibCompressor&) = delete;
  // Appends the zlib stream of in[0..n) to `out`; false (and `out` as it was) if libdeflate
  // could not.
  bool compress(const std::uint8_t* in, std::size_t n, std::vector<std::uint8_t>& out);

 private:
  libdeflate_compressor* libdeflate_ = nullptr;  // null: the fast encoder
};

}  // namespace skyrender
