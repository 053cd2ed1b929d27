#pragma once
// Radiance to the EXR frame's half floats: h = half(min(v / kExrUnit_cd_m2, 65504)) for every
// value, rounded to nearest even (Imath's half(float), image_writers.h for the units). Eight at a
// time with the F16C instructions where the CPU has them (VCVTPS2PH rounds to nearest even like
// Imath, which uses the same instruction when it is built for it), one at a time through Imath
// otherwise: the same bits either way (tests/output/writers_test.cpp). Why: converting a
// 1280x720 frame one value at a time cost ~7 ms of CPU, a quarter of writing its EXR.
#include <cstddef>
#include <cstdint>

namespace skyrender {

void radiance_to_half(const float* radiance_cd_m2, std::size_t n, std::uint16_t* half_bits);

}  // namespace skyrender
