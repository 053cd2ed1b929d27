#pragma once
// Colour conversions fixed by docs/spec/reference-atmosphere.md: CIE XYZ <-> Yxy <-> linear sRGB (Rec.709
// primaries, D65). The XYZ -> RGB matrix is the spec's (IEC 61966-2-1, 4-digit form); RGB -> XYZ
// is its exact inverse so that a round trip is the identity to double precision.
#include "core/common/rgb.h"

namespace skyrender {

struct Xyz {
  double X = 0.0, Y = 0.0, Z = 0.0;
  constexpr bool operator==(const Xyz&) const = default;
};

// Luminance Y (cd m^-2 when XYZ is photometric) and chromaticity x, y.
struct Yxy {
  double Y = 0.0, x = 0.0, y = 0.0;
};

// x = X / (X+Y+Z), y = Y / (X+Y+Z). A black colour (X+Y+Z = 0) has no chromaticity; it is given
// the D65 white point so that downstream conversions stay finite.
Yxy to_Yxy(const Xyz& c);
// X = x Y / y, Z = (1 - x - y) Y / y. y <= 0 is not a colour: returns black.
Xyz to_xyz(const Yxy& c);

// Linear sRGB from XYZ with the spec's matrix
//   ( 3.2406 -1.5372 -0.4986 ; -0.9689 1.8758 0.0415 ; 0.0557 -0.2040 1.0570 ).
Rgb to_linear_srgb(const Xyz& c);
// Its exact inverse.
Xyz to_xyz(const Rgb& c);

}  // namespace skyrender
