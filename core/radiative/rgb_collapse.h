#pragma once
// Spectra collapsed to the renderer's Rgb (linear Rec.709, cd m^-2) as dot products. Both
// collapses are linear in the spectrum, so each is a weight per channel and wavelength:
//   * radiance:      spectrum_to_rgb(L)_c = sum_i w_c(i) L(i), w_c(i) = spectrum_to_rgb(L = 1 at
//                    sample i alone)_c (core/spectral/spectral_data.h);
//   * transmittance: of sunlit white, rgb_transmittance(T)_c = clamp(rgb(T E_sun)_c / rgb(E_sun)_c, 0, 1)
//                    = clamp(sum_i t_c(i) T(i), 0, 1), t_c(i) = rgb(E_sun at sample i alone)_c / rgb(E_sun)_c,
//                    E_sun the extraterrestrial solar spectrum.
// Why a transmittance of sunlit white and not of each channel's own: an object lit by the sun has
// the sun's spectrum, so this is what its light keeps. The float forms are for the tables built on
// the solver's float spectra (view_table.h, the precomputed model); they agree with the double
// forms to float rounding (tested), and the transmittance of T = 1 is exactly 1 in both.
#include <array>

#include "core/common/rgb.h"
#include "core/radiative/float_spectrum.h"
#include "core/spectral/spectrum.h"

namespace skyrender {

struct RgbWeights {
  std::array<std::array<float, kSpectrumSamples>, 3> radiance;       // w_c(i)
  std::array<std::array<float, kSpectrumSamples>, 3> transmittance;  // t_c(i)
};
const RgbWeights& rgb_weights();

// rgb_transmittance(T) in double (the definition above).
Rgb rgb_transmittance(const Spectrum& transmittance);

// The float forms.
Rgb rgb_radiance_f(const FloatSpectrum& radiance);
Rgb rgb_transmittance_f(const FloatSpectrum& transmittance);

}  // namespace skyrender
