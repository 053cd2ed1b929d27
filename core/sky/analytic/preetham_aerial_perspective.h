#pragma once
// The aerial perspective of Preetham, Shirley & Smits 1999 (the `preetham` model's, see
// preetham_model.cpp for its derivation and what of it is RECONSTRUCTED), as a part that a sky-only
// model can carry: the ground-observer sky models (hosek-wilkie, cie-clear, cie-overcast) have no
// aerial perspective of their own, and a terrain frame without one shows a mountain 100 km away as
// crisp and as bright as one at 1 km. The same equations as preetham_model.cpp:
//   L = L0 tau(s) + L_in(s),  tau(s) = exp(-(beta_R s_R + beta_M s_M)),
//   s_i = s exp(-h0 / H_i) (1 - exp(-a_i)) / a_i,  a_i = s cos(theta) / H_i   (flat Earth),
//   L_in = E_sun (beta_R p_R s_R + beta_M p_M s_M) / (beta_R s_R + beta_M s_M) (1 - tau(s)),
// beta_R from the refractive-index formula, beta_M from the turbidity formula
// (scattering_coefficients.h), E_sun Preetham's Appendix 1 sun at the ground (preetham_sunlight.h),
// Rayleigh and Henyey-Greenstein (aerosol_g) phases, the scale heights of the AtmosphereParameters.
#include "core/atmosphere/atmosphere_parameters.h"
#include "core/common/earth.h"
#include "core/sky/analytic/rgb_wavelengths.h"
#include "core/sky/atmosphere_model.h"

namespace skyrender {

class PreethamAerialPerspective {
 public:
  // Per-frame constants. turbidity >= 1 (beta_M < 0 below 0.995), sun zenith clamped to [0, 90]
  // deg for the sunlight, observer altitude clamped to >= 0.
  void prepare(const AtmosphereParameters& parameters, double turbidity, double sun_zenith_rad, double observer_altitude_m);

  // The equations of the file comment; length clamped to [0, 1e7] m (NaN: 0).
  SegmentLight segment(const glm::dvec3& view_sun_frame, double length_m) const;
  // The same on FloatV lanes (float, fast_exp), lanes [0, views.padded_count()).
  void segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const;

  // E_sun at the ground per RGB channel (Rgb units: cd m^-2 sr for the luminance, i.e. lux), for a
  // model that lights its ground with the same sun.
  const ChannelValues& sun_rgb() const { return sun_rgb_; }
  // Cosine of the zenith angle of the observer's geometric horizon (earth::mu_horizon).
  double mu_horizon() const { return mu_horizon_; }
  // Distance (m) from the observer to the ground sphere along a view of cos(zenith) mu below the
  // geometric horizon (the nearer intersection; 0 when the ray misses, which the caller avoids).
  double distance_to_ground_m(double mu) const;

 private:
  AtmosphereParameters params_{};
  glm::dvec3 sun_dir_{0.0, 0.0, 1.0};
  double observer_radius_m_ = earth::kGroundRadius_m, mu_horizon_ = 0.0;
  double density_R_at_observer_ = 1.0, density_M_at_observer_ = 1.0;
  ChannelValues beta_R_per_m_{}, beta_M_per_m_{}, sun_rgb_{};
  float beta_R_f_[kRgbChannels]{}, beta_M_f_[kRgbChannels]{}, sun_f_[kRgbChannels]{};
  float density_R_f_ = 1.0f, density_M_f_ = 1.0f, inv_H_R_f_ = 0.0f, inv_H_M_f_ = 0.0f;
};

}  // namespace skyrender
