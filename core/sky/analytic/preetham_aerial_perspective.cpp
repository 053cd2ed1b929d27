// The arithmetic is preetham_model.cpp's segment() and segment_batch(), unchanged, so that the
// models carrying this part and `preetham` attenuate a terrain alike for the same atmosphere.
#include "core/sky/analytic/preetham_aerial_perspective.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/common/fast_exp.h"
#include "core/sky/analytic/beer_lambert.h"
#include "core/sky/analytic/exponential_optical_depth.h"
#include "core/sky/analytic/phase_functions.h"
#include "core/sky/analytic/preetham_sunlight.h"
#include "core/sky/analytic/scattering_coefficients.h"

namespace skyrender {

void PreethamAerialPerspective::prepare(const AtmosphereParameters& p, double turbidity, double sun_zenith_rad,
                                        double observer_altitude_m) {
  params_ = p;
  const double T = std::max(1.0, turbidity);
  const double ts = std::clamp(sun_zenith_rad, 0.0, 0.5 * kPi);
  sun_dir_ = {std::sin(ts), 0.0, std::cos(ts)};
  const double h0_m = std::max(0.0, observer_altitude_m);
  observer_radius_m_ = p.ground_radius_m + h0_m;
  mu_horizon_ = earth::mu_horizon(observer_radius_m_);
  density_R_at_observer_ = std::exp(-h0_m / p.rayleigh_scale_height_m);
  density_M_at_observer_ = std::exp(-h0_m / p.aerosol_scale_height_m);
  const ChannelValues& e0 = extraterrestrial_irradiance_at_rgb_W_m2_nm();
  const ChannelValues& k = rgb_per_spectral_unit();
  for (std::size_t i = 0; i < kRgbChannels; ++i) {
    const double lambda_nm = kRgbWavelengths_nm[i];
    beta_R_per_m_[i] = rayleigh_beta_from_refractive_index_per_m(lambda_nm);
    beta_M_per_m_[i] = mie_beta_from_turbidity_per_m(T, lambda_nm);
    sun_rgb_[i] = k[i] * e0[i] * preetham_sun_transmittance(T, ts, lambda_nm);
    beta_R_f_[i] = static_cast<float>(beta_R_per_m_[i]);
    beta_M_f_[i] = static_cast<float>(beta_M_per_m_[i]);
    sun_f_[i] = static_cast<float>(sun_rgb_[i]);
  }
  density_R_f_ = static_cast<float>(density_R_at_observer_);
  density_M_f_ = static_cast<float>(density_M_at_observer_);
  inv_H_R_f_ = static_cast<float>(1.0 / p.rayleigh_scale_height_m);
  inv_H_M_f_ = static_cast<float>(1.0 / p.aerosol_scale_height_m);
}

SegmentLight PreethamAerialPerspective::segment(const glm::dvec3& view, double length_m) const {
  // Clamped to [0, 10 000 km] (NaN maps to 0): an infinite length would make s * 0 below.
  const double s_m = std::min(std::max(0.0, length_m), 1e7);
  const double climb_m = s_m * view.z;
  const double sR = s_m * density_R_at_observer_ * exponential_path_factor(climb_m / params_.rayleigh_scale_height_m);
  const double sM = s_m * density_M_at_observer_ * exponential_path_factor(climb_m / params_.aerosol_scale_height_m);
  const double cos_t = glm::dot(view, sun_dir_);
  const double pR = rayleigh_phase_per_sr(cos_t);
  const double pM = henyey_greenstein_phase_per_sr(cos_t, params_.aerosol_g);
  ChannelValues fex{}, lin{};
  for (std::size_t i = 0; i < kRgbChannels; ++i) {
    const double tau_R = beta_R_per_m_[i] * sR, tau_M = beta_M_per_m_[i] * sM;
    const double tau = tau_R + tau_M;
    const Extinction e = beer_lambert(tau);
    fex[i] = e.transmittance;
    lin[i] = tau > 0.0 ? (tau_R * pR + tau_M * pM) / tau * sun_rgb_[i] * e.scattered : 0.0;
  }
  return SegmentLight{channels_as_rgb(fex), channels_as_rgb(lin)};
}

void PreethamAerialPerspective::segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const {
  const FloatV zero(0.0f);
  for (int i = 0; i < views.padded_count(); i += FloatV::kLanes) {
    const FloatV x = FloatV::load(views.x + i), z = FloatV::load(views.z + i);
    const FloatV s = min(max(FloatV::load(views.length_m + i), zero), FloatV(1e7f));
    const FloatV climb = s * z;
    const FloatV sR = s * FloatV(density_R_f_) * exponential_path_factor(climb * FloatV(inv_H_R_f_));
    const FloatV sM = s * FloatV(density_M_f_) * exponential_path_factor(climb * FloatV(inv_H_M_f_));
    const FloatV cos_t = x * FloatV(static_cast<float>(sun_dir_.x)) + z * FloatV(static_cast<float>(sun_dir_.z));
    const FloatV pR = rayleigh_phase_per_sr(cos_t);
    const FloatV pM = henyey_greenstein_phase_per_sr(cos_t, static_cast<float>(params_.aerosol_g));
    float* t_out[3] = {transmittance.r + i, transmittance.g + i, transmittance.b + i};
    float* s_out[3] = {inscatter.r + i, inscatter.g + i, inscatter.b + i};
    for (std::size_t c = 0; c < kRgbChannels; ++c) {
      const FloatV tau_R = FloatV(beta_R_f_[c]) * sR, tau_M = FloatV(beta_M_f_[c]) * sM;
      const FloatV tau = tau_R + tau_M;
      const ExtinctionLanes<FloatV> e = fast_beer_lambert(tau);
      const FloatV positive = tau > zero;
      e.transmittance.store(t_out[c]);
      select(positive, (tau_R * pR + tau_M * pM) / select(positive, tau, FloatV(1.0f)) * FloatV(sun_f_[c]) * e.scattered, zero)
          .store(s_out[c]);
    }
  }
}

double PreethamAerialPerspective::distance_to_ground_m(double mu) const {
  const double r = observer_radius_m_, R = params_.ground_radius_m;
  const double disc = r * r * (mu * mu - 1.0) + R * R;
  if (disc < 0.0) return std::max(0.0, -r * mu);
  return std::max(0.0, -r * mu - std::sqrt(disc));
}

}  // namespace skyrender
