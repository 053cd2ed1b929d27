// libFuzzer target: the thesis LUT parser (core/sky/perez_lut/lut_file.h) on arbitrary bytes. The first
// byte chooses the mode: odd, the bytes as they are (the checksum rejects nearly every mutation);
// even, the rest with its last 8 bytes replaced by the right checksum, so that mutations reach the
// header, axis and cell validation behind it. Only InputError is an acceptable failure.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/common/error.h"
#include "core/common/fnv1a.h"
#include "core/sky/perez_lut/lut_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 0 && bytes.size() >= 8) {
    const std::uint64_t sum = skyrender::fnv1a64(std::string_view(bytes).substr(0, bytes.size() - 8));
    for (int i = 0; i < 8; ++i) bytes[bytes.size() - 8 + i] = static_cast<char>(sum >> (8 * i));
  }
  try {
    const skyrender::ThesisLut lut = skyrender::parse_lut(bytes, "fuzz.lut");
    // A LUT that parses serializes to bytes that parse to the same LUT (converged flags other than
    // 0/1 are normalised, so compare the second round trip).
    const std::string once = skyrender::serialize_lut(lut);
    if (skyrender::serialize_lut(skyrender::parse_lut(once, "fuzz-roundtrip.lut")) != once) __builtin_trap();
  } catch (const skyrender::InputError&) {
  }
  return 0;
}
