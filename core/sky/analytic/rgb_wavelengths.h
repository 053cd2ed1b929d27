#pragma once
// The three wavelengths at which every RGB model of this folder evaluates its physics, and the one
// convention that turns a spectral radiance at those three wavelengths into an Rgb.
//
// Wavelengths: 680, 550 and 440 nm (red, green, blue). They are Bruneton's RGB wavelengths and lie
// on the project's 10 nm grid, so E_sun(lambda_c) is a tabulated sample, not an interpolation. The
// Hoffman & Preetham ports use 650/570/475 nm; a different triple gives a different colour for the
// same physics, so all models here share this one.
//
// Convention (radiometric -> Rgb): channel c of the Rgb is k_c * L(lambda_c), with
//   k_c = RGB_c(E_sun) / E_sun(lambda_c),
// RGB_c(E_sun) the c-th component of spectrum_to_rgb() of the whole extraterrestrial solar spectrum
// and E_sun(lambda_c) = sample_at(solar_irradiance_W_m2_nm(), lambda_c). Why: a model that has the
// spectrum only at three wavelengths cannot integrate the colour matching functions; this choice is
// the one that maps the unattenuated sun exactly to its true colour and luminance, and any
// spectrally flat transmittance keeps that colour. Units: L in W m^-2 sr^-1 nm^-1 gives an Rgb whose
// luminance is cd m^-2 (core/common/rgb.h).
#include <array>
#include <cstddef>

#include "core/common/rgb.h"

namespace skyrender {

inline constexpr std::size_t kRgbChannels = 3;
// One value per RGB wavelength (a coefficient, an optical depth, a spectral radiance ...).
using ChannelValues = std::array<double, kRgbChannels>;

inline constexpr ChannelValues kRgbWavelengths_nm{680.0, 550.0, 440.0};

// E_sun(lambda_c), extraterrestrial, W m^-2 nm^-1.
const ChannelValues& extraterrestrial_irradiance_at_rgb_W_m2_nm();

// k_c of the file comment: Rgb units per W m^-2 sr^-1 nm^-1 (so cd m^-2 per W m^-2 sr^-1 nm^-1
// for the luminance).
const ChannelValues& rgb_per_spectral_unit();

// Spectral radiance at the three wavelengths (W m^-2 sr^-1 nm^-1) -> Rgb by the convention above.
inline Rgb spectral_radiance_to_rgb(const ChannelValues& L_W_m2_sr_nm) {
  const ChannelValues& k = rgb_per_spectral_unit();
  return Rgb{static_cast<float>(k[0] * L_W_m2_sr_nm[0]), static_cast<float>(k[1] * L_W_m2_sr_nm[1]),
             static_cast<float>(k[2] * L_W_m2_sr_nm[2])};
}

// A dimensionless per-wavelength quantity (a transmittance) as an Rgb, channel by channel.
inline Rgb channels_as_rgb(const ChannelValues& v) {
  return Rgb{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

}  // namespace skyrender
