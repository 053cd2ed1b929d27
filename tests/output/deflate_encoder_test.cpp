// core/output/deflate_encoder: every stream inflates (libdeflate's inflater, an independent
// implementation of RFC 1950/1951) to its input, on the inputs that reach each path of the
// encoder: empty and tiny inputs, inputs shorter than the far distance, incompressible bytes (the
// stored blocks), long runs (the longest matches, across 64 KiB blocks), bytes repeating at one
// distance or the other, image-like rows, and sizes around the block boundary.
#include <gtest/gtest.h>
#include <libdeflate.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/output/deflate_encoder.h"

namespace skyrender {
namespace {

std::vector<std::uint8_t> inflate(const std::vector<std::uint8_t>& stream, std::size_t expected_size) {
  libdeflate_decompressor* d = libdeflate_alloc_decompressor();
  std::vector<std::uint8_t> out(expected_size + 1);
  std::size_t got = 0;
  const libdeflate_result r = libdeflate_zlib_decompress(d, stream.data(), stream.size(), out.data(), out.size(), &got);
  libdeflate_free_decompressor(d);
  EXPECT_EQ(r, LIBDEFLATE_SUCCESS);
  out.resize(r == LIBDEFLATE_SUCCESS ? got : 0);
  return out;
}

std::vector<std::uint8_t> compress(const std::vector<std::uint8_t>& in) {
  std::vector<std::uint8_t> out = {0xAB};  // the encoder appends
  zlib_compress_fast(in.data(), in.size(), out);
  EXPECT_EQ(out[0], 0xAB);
  out.erase(out.begin());
  return out;
}

std::uint32_t next(std::uint32_t& state) { return state = state * 1664525u + 1013904223u; }

TEST(DeflateEncoder, EveryStreamInflatesToItsInput) {
  std::uint32_t state = 7;
  struct Case {
    std::string name;
    std::vector<std::uint8_t> bytes;
  };
  std::vector<Case> cases;
  cases.push_back({"empty", {}});
  cases.push_back({"one byte", {42}});
  cases.push_back({"two bytes", {1, 1}});
  cases.push_back({"five equal bytes", {9, 9, 9, 9, 9}});
  std::vector<std::uint8_t> random(200000);
  for (auto& b : random) b = static_cast<std::uint8_t>(next(state) >> 24);
  cases.push_back({"random", random});
  cases.push_back({"zeros", std::vector<std::uint8_t>(300000, 0)});
  std::vector<std::uint8_t> periodic(100003);
  for (std::size_t i = 0; i < periodic.size(); ++i) periodic[i] = static_cast<std::uint8_t>((i % 3) * 40 + (i / 5000));
  cases.push_back({"period 3", periodic});
  // Rows like a SUB-filtered sky over terrain: smooth differences, noise, flat stretches.
  std::vector<std::uint8_t> image(3 * 1280 * 40 + 40);
  for (std::size_t i = 0; i < image.size(); ++i) {
    const double x = static_cast<double>(i % 3841);
    image[i] = i % 3841 < 1500 ? static_cast<std::uint8_t>(1 + (i % 3)) : (i % 3841 < 2500 ? static_cast<std::uint8_t>(next(state) >> 29) : static_cast<std::uint8_t>(std::lround(4 * std::sin(x / 50))));
  }
  cases.push_back({"image rows", image});
  for (std::size_t n : {65535u, 65536u, 65537u, 131075u}) {
    std::vector<std::uint8_t> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(i % 7 == 0 ? next(state) >> 24 : 128);
    cases.push_back({"sparse noise, " + std::to_string(n) + " bytes", v});
  }
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::vector<std::uint8_t> stream = compress(c.bytes);
    EXPECT_EQ(inflate(stream, c.bytes.size()), c.bytes);
    // Never much larger than the input (stored blocks: 5 bytes a 64 KiB, 6 of zlib's own).
    EXPECT_LE(stream.size(), c.bytes.size() + 5 * (c.bytes.size() / 65535 + 1) + 6);
  }
}

TEST(DeflateEncoder, FindsTheMatchesAtItsTwoDistances) {
  // Runs compress to almost nothing (258-byte matches), and so do three bytes repeating (the far
  // distance); the same triplets shuffled so that they never repeat at 1 or 3 bytes do not.
  const std::vector<std::uint8_t> zeros(1 << 20, 0);
  EXPECT_LT(compress(zeros).size(), zeros.size() / 200);
  std::vector<std::uint8_t> triplets(1 << 20);
  std::uint32_t state = 3;
  std::uint8_t t[3] = {};
  for (std::size_t i = 0; i < triplets.size(); ++i) {
    if (i % 3000 == 0) t[0] = static_cast<std::uint8_t>(next(state) >> 24), t[1] = t[0] + 85, t[2] = t[0] + 170;
    triplets[i] = t[i % 3];
  }
  EXPECT_LT(compress(triplets).size(), triplets.size() / 100);
  // Each byte a function of its position's pair (i / 2): equal to its neighbour two back or none.
  std::vector<std::uint8_t> pairs(1 << 20);
  for (std::size_t i = 0; i < pairs.size(); ++i) pairs[i] = static_cast<std::uint8_t>((i / 2) * 37 + (i % 2) * 101 + (i / 4096));
  EXPECT_GT(compress(pairs).size(), pairs.size() / 2);
}

}  // namespace
}  // namespace skyrender
