// Preetham, Shirley & Smits 1999. Choices, each next to its equation:
//
// Sky (Section 3 and Appendix 2 of the paper):
// * Y, x, y from the Perez function with the paper's coefficients, normalised by the zenith values
//   (preetham_sky.h). Y_z is printed in kcd m^-2: times 1000 for cd m^-2. Yxy -> XYZ -> linear
//   Rec.709 (core/spectral/color.h); a channel that falls out of gamut below 0 is clamped to 0.
// * At altitude: the paper's sky is a fit for a ground observer with no altitude parameter, so it
//   is evaluated unchanged at every altitude (what "ground-only" means for a flight renderer);
//   the observer's altitude enters the aerial perspective and the horizon only.
// * Views between the horizontal and the observer's geometric horizon: the Perez form is undefined
//   for cos(theta) <= 0, so the horizon value (theta = 90 deg) is held, with the view's own gamma.
// * Below the geometric horizon: the ground, Lambertian with the scene's albedo, lit by the
//   paper's sun (Appendix 1) and by its own sky (the Perez sky integrated over the upper hemisphere
//   in prepare()), seen through the aerial perspective up to the ground.
// Known failure ranges, refused (refuse(), valid_range()), each checked from the formulas at run
// time rather than from a hard-coded number:
// * Y_z < 0: T < 1.118 at a high sun (and T > 11.23 at a horizon sun);
// * B_Y = -0.3554 T + 0.4275 > 0 (T < 1.203): exp(B / cos theta) blows up at the horizon;
// * 1 + A_Y exp(B_Y) < 0.1 (T < 1.849): this zenith factor of the normalisation F_Y(0, theta_s)
//   crosses 0 at T = 1.643 (found here from the published coefficients), where the luminance turns
//   negative towards the horizon and, just above, unbounded; below 0.1 the gradation term alone
//   makes the horizon more than 10 times the zenith, an order of magnitude beyond clear skies;
// * the sun below the horizon (theta_s > 90 deg): the fits do not cover it (the sky "turns
//   yellow" in ports).
//
// Aerial perspective (the paper's Section on aerial perspective):
//   L = L0 tau(s) + L_in(s),  tau(s) = exp(-(beta_R s_R + beta_M s_M)),
//   s_i = s exp(-h0 / H_i) (1 - exp(-a_i)) / a_i,  a_i = s cos(theta) / H_i
// the exponential-density integrals of a flat Earth from the observer's altitude h0 along the view
// (exponential_optical_depth.h, exact and stable for horizontal paths).
// RECONSTRUCTED (the paper's section was not available to us): the in-scattering is single
// scattering of the Appendix 1 sunlight (constant along the path),
//   L_in = E_sun (beta_R p_R s_R + beta_M p_M s_M) / (beta_R s_R + beta_M s_M) (1 - tau(s)),
// exact for each constituent alone and for densities proportional along the path. beta_R from the
// refractive-index formula, beta_M from the turbidity formula (scattering_coefficients.h), the
// scale heights of the scene's parameters (8 km, 1.2 km by default). The paper's Mie phase is its
// tabulated eta(theta); Henyey-Greenstein with the scene's g (0.8) stands in for it (RECONSTRUCTED).
#include "core/sky/analytic/preetham_model.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/common/earth.h"
#include "core/common/fast_angles.h"
#include "core/common/fast_exp.h"
#include "core/sky/analytic/exponential_optical_depth.h"
#include "core/sky/analytic/beer_lambert.h"
#include "core/sky/analytic/phase_functions.h"
#include "core/sky/analytic/preetham_aerial_perspective.h"
#include "core/sky/analytic/preetham_sky.h"
#include "core/sky/analytic/preetham_sunlight.h"
#include "core/sky/analytic/rgb_wavelengths.h"
#include "core/sky/analytic/scattering_coefficients.h"
#include "core/spectral/color.h"

namespace skyrender {
namespace {

// The smallest zenith factor 1 + A_Y exp(B_Y) accepted (see the file comment).
constexpr double kMinZenithGradation = 0.1;

class PreethamModel final : public AtmosphereModel {
 public:
  explicit PreethamModel(const AtmosphereParameters& p) : params_(p) {}

  std::string_view name() const override { return "preetham"; }

  std::string valid_range() const override {
    return "a ground-level sky (evaluated unchanged at any altitude); sun zenith 0..90 deg; turbidity "
           "where the published formulas stay positive and bounded: about 1.85 to 11.2 (Y_z < 0 below "
           "1.118, B_Y > 0 below 1.203, the zenith factor 1 + A_Y exp(B_Y) of F_Y(0, theta_s) below 0.1 "
           "under 1.849 and negative under 1.643, Y_z < 0 at a horizon sun above 11.23)";
  }

  std::optional<std::string> refuse(const SkyConditions& c) const override {
    const double T = params_.turbidity, ts = c.sun_zenith_rad;
    if (!std::isfinite(T) || !std::isfinite(ts) || !std::isfinite(c.observer_altitude_m))
      return "preetham: non-finite conditions";
    if (c.observer_altitude_m < 0.0) return "preetham: observer altitude must be >= 0 m";
    if (ts < 0.0 || ts > 0.5 * kPi)
      return "preetham: the sun must be above the horizon (sun zenith 0..90 deg); the fit does not cover twilight";
    const PreethamPerez k = preetham_perez_coefficients(T);
    if (preetham_zenith_luminance_kcd_m2(T, ts) <= 0.0)
      return "preetham: zenith luminance Y_z of the paper is <= 0 at this turbidity and sun (T < 1.118, or T > 11.23 at a low sun)";
    if (k.Y.B > 0.0)
      return "preetham: B_Y = -0.3554 T + 0.4275 > 0 (T < 1.203): the Perez term exp(B / cos theta) blows up at the horizon";
    if (1.0 + k.Y.A * std::exp(k.Y.B) < kMinZenithGradation)
      return "preetham: 1 + A_Y exp(B_Y) < 0.1 (T < 1.849): the Perez normalisation F_Y(0, theta_s) nears 0 "
             "(and is negative below T = 1.643), so the sky luminance is unbounded or negative";
    return std::nullopt;
  }

  bool prepare(const SkyConditions& c) override {
    if (prepared_ && c == conditions_) return false;
    prepared_ = true;
    conditions_ = c;
    ++rebuild_count_;
    // Guard against being prepared with refused conditions: clamp into the formulas' domain so
    // that nothing non-finite can come out (the renderer refuses them before).
    const double T = std::clamp(params_.turbidity, 1.85, 11.2);
    const double ts = std::clamp(c.sun_zenith_rad, 0.0, 0.5 * kPi);
    perez_ = preetham_perez_coefficients(T);
    zenith_Y_cd_m2_ = std::max(0.0, 1000.0 * preetham_zenith_luminance_kcd_m2(T, ts));
    zenith_x_ = preetham_zenith_x(T, ts);
    zenith_y_ = preetham_zenith_y(T, ts);
    F0_Y_ = perez_F(perez_.Y, 1.0, ts, std::cos(ts));
    F0_x_ = perez_F(perez_.x, 1.0, ts, std::cos(ts));
    F0_y_ = perez_F(perez_.y, 1.0, ts, std::cos(ts));
    sun_dir_ = {std::sin(ts), 0.0, std::cos(ts)};

    // The aerial perspective and the sun at the ground (preetham_aerial_perspective.h), with the
    // sky's clamped turbidity; its sun zenith clamp to 90 deg changes nothing the model answers
    // (it refuses a sun below the horizon).
    aerial_.prepare(params_, T, c.sun_zenith_rad, c.observer_altitude_m);
    const ChannelValues& sun_rgb = aerial_.sun_rgb();

    // Ground irradiance: direct sun E cos(theta_s) plus the Perez sky, E_sky = int L cos(theta) dOmega
    // over the upper hemisphere (midpoint rule, 32 x 64; symmetric in azimuth about the sun).
    ChannelValues E_ground{};
    const double cos_s = std::max(0.0, std::cos(c.sun_zenith_rad));
    for (std::size_t i = 0; i < kRgbChannels; ++i) E_ground[i] = sun_rgb[i] * cos_s;
    constexpr int kTheta = 32, kPhi = 64;
    const double dtheta = 0.5 * kPi / kTheta, dphi = kPi / kPhi;
    for (int a = 0; a < kTheta; ++a) {
      const double th = (a + 0.5) * dtheta;
      for (int b = 0; b < kPhi; ++b) {
        const double ph = (b + 0.5) * dphi;
        const glm::dvec3 v{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
        const Rgb L = perez_sky(v);
        const double w = 2.0 * std::cos(th) * std::sin(th) * dtheta * dphi;  // both azimuth halves
        for (int i = 0; i < 3; ++i) E_ground[i] += L[i] * w;
      }
    }
    for (std::size_t i = 0; i < kRgbChannels; ++i) ground_rgb_[i] = params_.ground_albedo / kPi * E_ground[i];

    const auto folded = [](const PerezCoefficients& k, double scale) {
      return PerezF{static_cast<float>(scale), static_cast<float>(k.A * scale), static_cast<float>(k.B), static_cast<float>(k.C),
                    static_cast<float>(k.D), static_cast<float>(k.E)};
    };
    perez_Y_ = folded(perez_.Y, zenith_Y_cd_m2_ / F0_Y_);
    perez_x_ = folded(perez_.x, zenith_x_ / F0_x_);
    perez_y_ = folded(perez_.y, zenith_y_ / F0_y_);
    for (int j = 0; j < 3; ++j) {  // the XYZ -> linear sRGB matrix, column by column
      const Rgb column = to_linear_srgb(Xyz{j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0, j == 2 ? 1.0 : 0.0});
      for (int c = 0; c < 3; ++c) xyz_to_rgb_[c][j] = column[c];
    }
    return true;
  }

  Rgb sky_radiance(const glm::dvec3& view) const override {
    if (view.z >= aerial_.mu_horizon()) return perez_sky(view);
    const double d_m = aerial_.distance_to_ground_m(view.z);
    const SegmentLight seg = segment(view, d_m);
    const Rgb ground{static_cast<float>(ground_rgb_[0]), static_cast<float>(ground_rgb_[1]),
                     static_cast<float>(ground_rgb_[2])};
    return ground * seg.transmittance + seg.inscatter;
  }

  void sky_radiance_batch(const ViewBatch& views, RgbBatch& radiance) const override {
    const double mu_horizon = aerial_.mu_horizon();
    const FloatV mu_h(static_cast<float>(mu_horizon));
    for (int i = 0; i < views.padded_count(); i += FloatV::kLanes) {
      const FloatV x = FloatV::load(views.x + i), z = FloatV::load(views.z + i);
      perez_sky(x, z, radiance.r + i, radiance.g + i, radiance.b + i);
      // Below the geometric horizon (the ground; rare in a frame, whose ground pixels are objects):
      // the per-direction form, lane by lane.
      const FloatV below = z < mu_h;
      if (!any(below)) continue;
      for (int k = 0; k < FloatV::kLanes; ++k)
        if (views.z[i + k] < static_cast<float>(mu_horizon))
          radiance.set(i + k, sky_radiance(glm::dvec3(views.x[i + k], views.y[i + k], views.z[i + k])));
    }
  }

  // The paper's aerial perspective (flat-Earth exponential paths from the observer's altitude),
  // shared with the ground-observer sky models: preetham_aerial_perspective.h.
  void segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const override {
    aerial_.segment_batch(views, transmittance, inscatter);
  }

  SegmentLight segment(const glm::dvec3& view, double length_m) const override { return aerial_.segment(view, length_m); }

 private:
  // perez_sky() on the lanes of FloatV in float (views with sun-frame x and z), written to r, g, b.
  void perez_sky(FloatV view_x, FloatV view_z, float* r, float* g, float* b) const {
    const FloatV cos_theta = max(view_z, FloatV(1e-4f));  // perez_F's clamp (and max(0, z) before it)
    const FloatV cos_gamma =
        max(min(view_x * FloatV(static_cast<float>(sun_dir_.x)) + view_z * FloatV(static_cast<float>(sun_dir_.z)), FloatV(1.0f)),
            FloatV(-1.0f));
    const FloatV gamma = fast_acos(cos_gamma), cos2_gamma = cos_gamma * cos_gamma;
    const auto F = [&](const PerezF& k) {
      return (FloatV(k.P) + FloatV(k.Q) * fast_exp(FloatV(k.B) / cos_theta)) *
             (FloatV(1.0f) + FloatV(k.C) * fast_exp(FloatV(k.D) * gamma) + FloatV(k.E) * cos2_gamma);
    };
    const FloatV Y = F(perez_Y_), cx = F(perez_x_), cy = F(perez_y_);  // already times V_zenith / F(0, theta_s)
    // Yxy -> XYZ -> linear sRGB (core/spectral/color.h), a negative channel clamped to 0.
    const FloatV X = cx * Y / cy, Z = (FloatV(1.0f) - cx - cy) * Y / cy;
    float* out[3] = {r, g, b};
    for (int c = 0; c < 3; ++c)
      max(FloatV(xyz_to_rgb_[c][0]) * X + FloatV(xyz_to_rgb_[c][1]) * Y + FloatV(xyz_to_rgb_[c][2]) * Z, FloatV(0.0f)).store(out[c]);
  }

  // The Perez sky of the paper at a view above the horizontal (theta clamped to 90 deg).
  Rgb perez_sky(const glm::dvec3& view) const {
    const double cos_theta = std::max(0.0, view.z);
    const double cos_gamma = std::clamp(glm::dot(view, sun_dir_), -1.0, 1.0);
    const double gamma = std::acos(cos_gamma);
    Yxy c;
    c.Y = zenith_Y_cd_m2_ * perez_F(perez_.Y, cos_theta, gamma, cos_gamma) / F0_Y_;
    c.x = zenith_x_ * perez_F(perez_.x, cos_theta, gamma, cos_gamma) / F0_x_;
    c.y = zenith_y_ * perez_F(perez_.y, cos_theta, gamma, cos_gamma) / F0_y_;
    const Rgb rgb = to_linear_srgb(to_xyz(c));
    return Rgb{std::max(0.0f, rgb.r), std::max(0.0f, rgb.g), std::max(0.0f, rgb.b)};
  }



  AtmosphereParameters params_;
  bool prepared_ = false;
  SkyConditions conditions_{};
  PreethamPerez perez_{};
  double zenith_Y_cd_m2_ = 0.0, zenith_x_ = 0.0, zenith_y_ = 0.0;
  double F0_Y_ = 1.0, F0_x_ = 1.0, F0_y_ = 1.0;
  glm::dvec3 sun_dir_{0.0, 0.0, 1.0};
  PreethamAerialPerspective aerial_;
  ChannelValues ground_rgb_{};
  // The batch path's per-frame constants (prepare). A Perez function with its normalisation
  // V_zenith / F(0, theta_s) folded into the first factor: V = (P + Q exp(B / cos theta))
  // (1 + C exp(D gamma) + E cos^2 gamma), P = V_zenith / F0, Q = A P.
  struct PerezF {
    float P, Q, B, C, D, E;
  };
  PerezF perez_Y_{}, perez_x_{}, perez_y_{};
  float xyz_to_rgb_[3][3]{};
};

}  // namespace

std::unique_ptr<AtmosphereModel> make_preetham_model(const AtmosphereParameters& parameters) {
  return std::make_unique<PreethamModel>(parameters);
}

}  // namespace skyrender
