#pragma once
// The LUT file (format version 1; docs/thesis-model.md, "The LUT file"). All integers and doubles
// little-endian, doubles IEEE-754 binary64, no padding:
//
//   char[8]  magic "SKYRLUT\x1a"
//   u32      format version (1)
//   u32      n_layers, n_turbidities, n_sun_zeniths (each 1..1024)
//   u32      horizon mapping (perez.h), direction set (sky_directions.h), directions per map
//   u64      atmosphere hash, input hash
//   str      solver name, solver version           (str = u32 length <= 256, then the bytes)
//   f64[]    layer altitudes (m), turbidities, sun zeniths (deg)
//   cell[]   n_layers x n_turbidities x n_sun_zeniths, sun zenith fastest, each 192 bytes:
//              f64[15] A..E of Y, of x, of y; f64[3] zenith Y (cd m^-2), x, y;
//              f64[4] rms rel Y, max rel Y, max |dx|, max |dy|; u32[3] iterations; u32 converged
//   u64      checksum: FNV-1a 64 (fnv1a.h) of every byte before it
#include <filesystem>
#include <string>
#include <string_view>

#include "core/sky/perez_lut/lut.h"

namespace skyrender {

inline constexpr char kLutMagic[8] = {'S', 'K', 'Y', 'R', 'L', 'U', 'T', '\x1a'};
inline constexpr std::uint32_t kLutFormatVersion = 1;

std::string serialize_lut(const ThesisLut& lut);
// Validates magic, version, sizes, checksum and the values (finite, axes increasing); throws
// InputError "<file_name>: <cause>" otherwise.
ThesisLut parse_lut(std::string_view bytes, const std::string& file_name);

void write_lut(const std::filesystem::path& path, const ThesisLut& lut);  // atomically
ThesisLut read_lut(const std::filesystem::path& path);

// The checksum stored in (the last 8 bytes of) a serialized LUT.
std::uint64_t lut_checksum(std::string_view serialized);

}  // namespace skyrender
