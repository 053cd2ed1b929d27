// Hoffman & Preetham 2002, faithfully, per pixel. Choices, each next to its equation:
//
// * Constant density: beta_R and beta_M are their sea-level values along every path, whatever the
//   observer's or the object's altitude (the paper's homogeneous atmosphere; the model's known
//   weakness for flight, which Nielsen 2003 addresses).
// * beta_R from the refractive-index formula and beta_M from Preetham's turbidity formula, read in
//   the CGS units it is printed in (scattering_coefficients.h); no multipliers. The ATI-demo ports
//   carry a beta_R multiplier, a beta_M multiplier, an in-scatter multiplier, a sun intensity x100,
//   a distance scale 0.25 and a log2(e) factor for the base-2 exp of vs.1.1 shaders; none is
//   physics, so none is here and every exponential is natural-base.
// * Mie phase: the correct, normalised Henyey-Greenstein (1 - g^2) numerator (phase_functions.h);
//   the ports disagree ((1 - g)^2 in some, the denominator multiplied in another).
// * E_sun: the extraterrestrial irradiance at each RGB wavelength times Preetham's Appendix 1
//   transmittance at Kasten's air mass for a ground observer (preetham_sunlight.h), constant along
//   every path and independent of the observer's altitude, as in the paper. No direct sun, so a
//   black sky, when the sun is below the horizontal (no twilight in the paper).
// * Sky: the paper renders the sky dome with the same formula along the distance to the dome
//   (L0 = 0). The dome here is the top of a homogeneous atmosphere of thickness H_R = 8 km over the
//   spherical Earth (hoffman_preetham_dome_distance_m): that is the thickness at which a constant
//   sea-level density holds the true molecular column, so the zenith Rayleigh optical depth is the
//   real one and the horizon path (319 km) stays finite. The Mie column is then 8/1.2 times too
//   large -- the constant-density model's own error, kept.
// * Below the observer's geometric horizon: the in-scatter up to the ground plus the ground, a
//   Lambertian of the scene's albedo lit by the model's sun only, L0 = albedo / pi * E_sun cos(theta_s),
//   attenuated by Fex of the distance to the ground (from the observer's true altitude). Views between
//   the horizontal and the geometric horizon (an elevated observer) take the sky of the horizontal.
// * Per pixel, not per vertex: the paper evaluates per vertex and interpolates (Gouraud); the
//   renderer calls this for every pixel.
#include "core/sky/analytic/hoffman_preetham_model.h"

#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

#include "core/common/earth.h"
#include "core/sky/analytic/beer_lambert.h"
#include "core/sky/analytic/phase_functions.h"
#include "core/sky/analytic/preetham_sunlight.h"
#include "core/sky/analytic/rgb_wavelengths.h"
#include "core/sky/analytic/scattering_coefficients.h"

namespace skyrender {

double hoffman_preetham_dome_distance_m(double mu, double ground_radius_m, double dome_thickness_m) {
  const double R = ground_radius_m, H = dome_thickness_m;
  const double m = std::max(0.0, mu);
  return -R * m + std::sqrt(R * R * m * m + 2.0 * R * H + H * H);
}

namespace {

class HoffmanPreethamModel final : public AtmosphereModel {
 public:
  explicit HoffmanPreethamModel(const AtmosphereParameters& p) : params_(p) {}

  std::string_view name() const override { return "hoffman-preetham"; }

  std::string valid_range() const override {
    return "turbidity >= 1 (Preetham's haze concentration is negative below 0.995); any sun zenith "
           "(black sky beyond 90 deg: no twilight); any altitude, but with the sea-level density "
           "everywhere (constant-density atmosphere), so meant for low altitudes";
  }

  std::optional<std::string> refuse(const SkyConditions& c) const override {
    if (!std::isfinite(params_.turbidity) || params_.turbidity < 1.0)
      return "hoffman-preetham: turbidity must be >= 1 (Preetham's haze concentration c = (0.6544 T - 0.6510) 1e-16 is negative below T = 0.995)";
    if (!std::isfinite(c.sun_zenith_rad)) return "hoffman-preetham: sun zenith is not finite";
    if (!std::isfinite(c.observer_altitude_m) || c.observer_altitude_m < 0.0)
      return "hoffman-preetham: observer altitude must be finite and >= 0 m";
    return std::nullopt;
  }

  bool prepare(const SkyConditions& c) override {
    if (prepared_ && c == conditions_) return false;
    prepared_ = true;
    conditions_ = c;
    ++rebuild_count_;

    const double T = std::max(1.0, params_.turbidity);
    const ChannelValues& e0 = extraterrestrial_irradiance_at_rgb_W_m2_nm();
    const ChannelValues& k = rgb_per_spectral_unit();
    for (std::size_t i = 0; i < kRgbChannels; ++i) {
      const double lambda_nm = kRgbWavelengths_nm[i];
      beta_R_per_m_[i] = rayleigh_beta_from_refractive_index_per_m(lambda_nm);
      beta_M_per_m_[i] = mie_beta_from_turbidity_per_m(T, lambda_nm);
      beta_ext_per_m_[i] = beta_R_per_m_[i] + beta_M_per_m_[i];
      // E_sun in Rgb units: k_c E0(lambda_c) tau_sun(lambda_c).
      sun_rgb_[i] = k[i] * e0[i] * preetham_sun_transmittance(T, c.sun_zenith_rad, lambda_nm);
    }
    for (std::size_t i = 0; i < kRgbChannels; ++i) {
      rayleigh_weight_[i] = static_cast<float>(beta_R_per_m_[i] / beta_ext_per_m_[i] * sun_rgb_[i]);
      mie_weight_[i] = static_cast<float>(beta_M_per_m_[i] / beta_ext_per_m_[i] * sun_rgb_[i]);
    }
    sun_dir_ = {std::sin(c.sun_zenith_rad), 0.0, std::cos(c.sun_zenith_rad)};
    for (std::size_t i = 0; i < kRgbChannels; ++i) beta_ext_f_[i] = static_cast<float>(beta_ext_per_m_[i]);
    observer_radius_m_ = params_.ground_radius_m + std::max(0.0, c.observer_altitude_m);
    mu_horizon_ = earth::mu_horizon(observer_radius_m_);
    // The ground under the model's sun: L0 = albedo / pi * E_sun * cos(theta_s) (Lambert).
    const double cos_sun = std::max(0.0, std::cos(c.sun_zenith_rad));
    for (std::size_t i = 0; i < kRgbChannels; ++i)
      ground_rgb_[i] = params_.ground_albedo / kPi * sun_rgb_[i] * cos_sun;
    // The batch path's geometry in float, each term formed in double once per frame:
    // dome distance s = (2 R H + H^2) / (R mu + sqrt(R^2 mu^2 + 2 R H + H^2)) (the file's formula
    // without its cancellation), distance to the ground d = (r^2 - R^2) / (-r mu + sqrt(r^2 mu^2 -
    // (r^2 - R^2))) for a view below the geometric horizon.
    {
      const double R = params_.ground_radius_m, H = params_.rayleigh_scale_height_m, r = observer_radius_m_;
      dome_R_ = static_cast<float>(R);
      dome_c_ = static_cast<float>(2.0 * R * H + H * H);
      observer_r_ = static_cast<float>(r);
      observer_c_ = static_cast<float>((r - R) * (r + R));
      mu_horizon_f_ = static_cast<float>(mu_horizon_);
    }
    return true;
  }

  Rgb sky_radiance(const glm::dvec3& view) const override {
    const double mu = view.z;
    if (mu < mu_horizon_) {
      const double d_m = std::max(0.0, distance_to_ground_m(mu));
      return light(view, d_m, /*with_ground=*/true);
    }
    const double s_m = hoffman_preetham_dome_distance_m(mu, params_.ground_radius_m, params_.rayleigh_scale_height_m);
    return light(view, s_m, /*with_ground=*/false);
  }

  void sky_radiance_batch(const ViewBatch& views, RgbBatch& radiance) const override {
    const FloatV ground[3] = {FloatV(static_cast<float>(ground_rgb_[0])), FloatV(static_cast<float>(ground_rgb_[1])),
                              FloatV(static_cast<float>(ground_rgb_[2]))};
    for (int i = 0; i < views.padded_count(); i += FloatV::kLanes) {
      const FloatV mu = FloatV::load(views.z + i);
      const FloatV below = mu < FloatV(mu_horizon_f_);
      // Above the geometric horizon: the dome at mu clamped to >= 0.
      const FloatV m = max(mu, FloatV(0.0f));
      const FloatV R_m = FloatV(dome_R_) * m;
      const FloatV s_dome = FloatV(dome_c_) / (R_m + sqrt(R_m * R_m + FloatV(dome_c_)));
      // Below it: the ground from the observer; a grazing view (negative discriminant by rounding)
      // takes the tangent point -r mu.
      const FloatV r_mu = FloatV(observer_r_) * mu;
      const FloatV disc = r_mu * r_mu - FloatV(observer_c_);
      const FloatV s_ground = select(disc > FloatV(0.0f), FloatV(observer_c_) / (sqrt(max(disc, FloatV(0.0f))) - r_mu), -r_mu);
      const FloatV s = select(below, max(s_ground, FloatV(0.0f)), s_dome);
      FloatV t[3], l[3];
      scatter(FloatV::load(views.x + i), mu, s, t, l);
      (select(below, ground[0] * t[0], FloatV(0.0f)) + l[0]).store(radiance.r + i);
      (select(below, ground[1] * t[1], FloatV(0.0f)) + l[1]).store(radiance.g + i);
      (select(below, ground[2] * t[2], FloatV(0.0f)) + l[2]).store(radiance.b + i);
    }
  }

  void segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const override {
    for (int i = 0; i < views.padded_count(); i += FloatV::kLanes) {
      FloatV t[3], l[3];
      scatter(FloatV::load(views.x + i), FloatV::load(views.z + i), max(FloatV::load(views.length_m + i), FloatV(0.0f)), t, l);
      t[0].store(transmittance.r + i), t[1].store(transmittance.g + i), t[2].store(transmittance.b + i);
      l[0].store(inscatter.r + i), l[1].store(inscatter.g + i), l[2].store(inscatter.b + i);
    }
  }

  SegmentLight segment(const glm::dvec3& view, double length_m) const override {
    const double s_m = std::max(0.0, length_m);  // also maps NaN to 0
    const double cos_theta = glm::dot(view, sun_dir_);
    const float pR = static_cast<float>(rayleigh_phase_per_sr(cos_theta));
    const float pM = static_cast<float>(henyey_greenstein_phase_per_sr(cos_theta, params_.aerosol_g));
    float fex[kRgbChannels], lin[kRgbChannels];
    for (std::size_t i = 0; i < kRgbChannels; ++i) {
      // Fex = exp(-(beta_R + beta_M) s);
      // Lin = (beta_R p_R + beta_M p_M) / (beta_R + beta_M) * E_sun * (1 - Fex), the constant
      // factors beta_x / (beta_R + beta_M) * E_sun made once per frame (prepare). In float with
      // fast_beer_lambert: the pixel is stored in float anyway.
      const ExtinctionF e = fast_beer_lambert(static_cast<float>(beta_ext_per_m_[i] * s_m));
      fex[i] = e.transmittance;
      lin[i] = (rayleigh_weight_[i] * pR + mie_weight_[i] * pM) * e.scattered;
    }
    SegmentLight out;
    out.transmittance = Rgb{fex[0], fex[1], fex[2]};
    out.inscatter = Rgb{lin[0], lin[1], lin[2]};
    return out;
  }

 private:
  double distance_to_ground_m(double mu) const {
    // distance_to_ground of core/common/earth.h, on this model's ground radius.
    const double r = observer_radius_m_, R = params_.ground_radius_m;
    const double disc = r * r * (mu * mu - 1.0) + R * R;
    if (disc < 0.0) return -r * mu;  // grazing: the tangent point
    return -r * mu - std::sqrt(disc);
  }

  // Fex and Lin (the file's equations) on the lanes of FloatV: views with sun-frame x and z (the sun has no
  // y), path lengths s_m >= 0.
  void scatter(FloatV view_x, FloatV view_z, FloatV s_m, FloatV (&fex)[3], FloatV (&lin)[3]) const {
    const FloatV cos_theta = view_x * FloatV(static_cast<float>(sun_dir_.x)) + view_z * FloatV(static_cast<float>(sun_dir_.z));
    const FloatV pR = rayleigh_phase_per_sr(cos_theta);
    const FloatV pM = henyey_greenstein_phase_per_sr(cos_theta, static_cast<float>(params_.aerosol_g));
    for (std::size_t c = 0; c < kRgbChannels; ++c) {
      const ExtinctionLanes<FloatV> e = fast_beer_lambert(FloatV(beta_ext_f_[c]) * s_m);
      fex[c] = e.transmittance;
      lin[c] = (FloatV(rayleigh_weight_[c]) * pR + FloatV(mie_weight_[c]) * pM) * e.scattered;
    }
  }

  Rgb light(const glm::dvec3& view, double s_m, bool with_ground) const {
    const SegmentLight seg = segment(view, s_m);
    if (!with_ground) return seg.inscatter;
    const Rgb ground{static_cast<float>(ground_rgb_[0]), static_cast<float>(ground_rgb_[1]),
                     static_cast<float>(ground_rgb_[2])};
    return ground * seg.transmittance + seg.inscatter;
  }

  AtmosphereParameters params_;
  bool prepared_ = false;
  SkyConditions conditions_{};
  ChannelValues beta_R_per_m_{}, beta_M_per_m_{}, beta_ext_per_m_{};
  ChannelValues sun_rgb_{};     // k_c E_sun(lambda_c) at the ground, Rgb units
  float rayleigh_weight_[kRgbChannels]{}, mie_weight_[kRgbChannels]{};  // beta_x / beta_ext * E_sun
  ChannelValues ground_rgb_{};  // albedo / pi * E_sun cos(theta_s), Rgb radiance units
  glm::dvec3 sun_dir_{0.0, 0.0, 1.0};
  double observer_radius_m_ = earth::kGroundRadius_m;
  double mu_horizon_ = 0.0;
  // The batch path's per-frame constants (prepare).
  float beta_ext_f_[kRgbChannels]{};
  float dome_R_ = 0.0f, dome_c_ = 0.0f;          // R, 2 R H + H^2
  float observer_r_ = 0.0f, observer_c_ = 0.0f;  // r, r^2 - R^2
  float mu_horizon_f_ = 0.0f;
};

}  // namespace

std::unique_ptr<AtmosphereModel> make_hoffman_preetham_model(const AtmosphereParameters& parameters) {
  return std::make_unique<HoffmanPreethamModel>(parameters);
}

}  // namespace skyrender
