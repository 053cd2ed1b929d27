#pragma once
// The false-colour image of a comparison (`skyrender diff --out`): each pixel's CIEDE2000 on the
// ramp de2000_false_colour (false_colour.h). EXR gets the ramp in linear Rec.709 plus the raw
// difference as a channel "de2000"; PNG (any other extension OIIO knows) gets the ramp
// sRGB-encoded. Written atomically.
#include <string>
#include <vector>

namespace skyrender {

// Throws RunError naming the file when it cannot be written.
void write_de2000_image(const std::string& path, int width, int height, const std::vector<float>& de2000);

}  // namespace skyrender
