#pragma once
// FNV-1a, 64 bit (Fowler, Noll, Vo): the hash of the LUT's inputs and the checksum of the LUT
// file. Not cryptographic; it detects corruption and mismatched inputs, which is all it is for.
// Values are fed as their little-endian bytes (doubles by their IEEE-754 bit pattern), so the
// hash is the same on every machine and says "same bits", not "nearly equal".
#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace skyrender {

class Fnv1a64 {
 public:
  static constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ULL;
  static constexpr std::uint64_t kPrime = 0x100000001b3ULL;

  Fnv1a64& bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= kPrime;
    }
    return *this;
  }
  Fnv1a64& u64(std::uint64_t v) {
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
    return bytes(b, 8);
  }
  Fnv1a64& f64(double v) { return u64(std::bit_cast<std::uint64_t>(v)); }
  // Length-prefixed, so that ("ab", "c") and ("a", "bc") differ.
  Fnv1a64& str(std::string_view s) { return u64(s.size()).bytes(s.data(), s.size()); }

  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = kOffsetBasis;
};

inline std::uint64_t fnv1a64(std::string_view s) { return Fnv1a64().bytes(s.data(), s.size()).value(); }

}  // namespace skyrender
