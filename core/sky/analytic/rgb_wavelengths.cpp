#include "core/sky/analytic/rgb_wavelengths.h"

#include "core/spectral/spectral_data.h"

namespace skyrender {

const ChannelValues& extraterrestrial_irradiance_at_rgb_W_m2_nm() {
  static const ChannelValues e = [] {
    ChannelValues v{};
    for (std::size_t c = 0; c < kRgbChannels; ++c) v[c] = sample_at(solar_irradiance_W_m2_nm(), kRgbWavelengths_nm[c]);
    return v;
  }();
  return e;
}

const ChannelValues& rgb_per_spectral_unit() {
  static const ChannelValues k = [] {
    const Rgb sun_rgb = spectrum_to_rgb(solar_irradiance_W_m2_nm());
    const ChannelValues& e = extraterrestrial_irradiance_at_rgb_W_m2_nm();
    return ChannelValues{sun_rgb.r / e[0], sun_rgb.g / e[1], sun_rgb.b / e[2]};
  }();
  return k;
}

}  // namespace skyrender
