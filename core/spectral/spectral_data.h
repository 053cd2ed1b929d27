#pragma once
// The spectral facts of the reference atmosphere (docs/spec/reference-atmosphere.md, "Spectrum"), sampled
// at the 48 wavelengths 360..830 nm. Sources (kept with the CSVs in core/spectral/data/):
//   CIE 1931 2-degree colour matching functions, CVRL ciexyz31 table (5 nm);
//   extraterrestrial solar irradiance, ASTM G-173 ETR averaged over 10 nm bins;
//   ozone absorption cross-section, Serdyuchenko et al. 2014 (233 K), 10 nm bins.
#include "core/common/rgb.h"
#include "core/spectral/color.h"
#include "core/spectral/spectrum.h"

namespace skyrender {

const Spectrum& cie_xbar();
const Spectrum& cie_ybar();
const Spectrum& cie_zbar();
// Colour matching functions at any wavelength in [360, 830] nm, linear between the 5 nm rows.
Xyz cie_cmf_at(double lambda_nm);

const Spectrum& solar_irradiance_W_m2_nm();    // extraterrestrial, at the top of the atmosphere
const Spectrum& ozone_cross_section_m2();       // per molecule
// Linear interpolation of a 48-sample spectrum at any wavelength (clamped at the ends).
double sample_at(const Spectrum& s, double lambda_nm);

// Photometric tristimulus of a spectral radiance (or irradiance):
//   X = 683 lm/W * sum_i L(lambda_i) xbar(lambda_i) * 10 nm, likewise Y, Z.
// Y is luminance in cd m^-2 for radiance (illuminance in lux for irradiance).
Xyz spectrum_to_xyz(const Spectrum& L);
// Linear sRGB of the same (core/common/rgb.h units).
Rgb spectrum_to_rgb(const Spectrum& L);

}  // namespace skyrender
