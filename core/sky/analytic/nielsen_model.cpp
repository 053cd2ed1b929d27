// Nielsen 2003. Choices, each next to its equation:
//
// * The form: Hoffman & Preetham's, with Fex = exp(-(beta_R s_R + beta_M s_M)) and the phase ratio
//   (beta_R(theta) + beta_M(theta)) / (beta_R + beta_M) of the sea-level coefficients, as his
//   thesis prints it (quoted in the seed thesis and by readers of his). Kept faithfully although the
//   ratio ignores that haze thins 7 times faster than air (at 10 km the path holds almost no haze,
//   yet the Mie lobe keeps its sea-level weight); weighting by beta_i s_i would fix it.
// * beta_R, beta_M: Hoffman & Preetham's sea-level values (refractive index; Preetham's turbidity
//   formula in its CGS units; scattering_coefficients.h). RECONSTRUCTED: that he kept these.
// * s_R, s_M: density exp(-z / H) with the scene's scale heights (8 km, 1.2 km by default;
//   RECONSTRUCTED), integrated exactly along the ray over the spherical Earth by pieces of <= 20 km
//   (spherical_optical_length.h): exact for horizontal paths, no flat-Earth error on long ones.
// * Rayleigh phase: his 1 + cos^2 / 2, normalised over the sphere (nielsen_rayleigh_phase_per_sr).
//   Mie: Henyey-Greenstein with the (1 - g^2) numerator (phase_functions.h), g from the scene.
// * E_sun, RECONSTRUCTED "per his method": the extraterrestrial irradiance attenuated along the
//   ray from the observer to the sun through the same two constituents,
//   E_sun = E0 exp(-(beta_R s_R,sun + beta_M s_M,sun)), so the sun reddens at low elevation and
//   whitens with altitude; 0 when the sun is below the observer's geometric horizon (the sun sets
//   later at altitude; no twilight after). Constant along each path, as in Hoffman & Preetham. No
//   ozone (not in the form).
// * Sky: the same formula along the view ray to the top of the atmosphere (the scene's top radius).
//   s_R, s_M depend on the view's cosine only, so prepare() tabulates them over mu (256 nodes above
//   and 256 below the observer's horizon, dense near it) and sky_radiance() interpolates: a lookup
//   and three exp's per pixel.
// * Below the observer's geometric horizon: the ground, Lambertian with the scene's albedo, lit by
//   the sun as attenuated down to the ground (s_R, s_M from the ground to the sun), seen through
//   Fex and Lin of the path to the ground.
#include "core/sky/analytic/nielsen_model.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/common/earth.h"
#include "core/sky/analytic/beer_lambert.h"
#include "core/sky/analytic/phase_functions.h"
#include "core/sky/analytic/rgb_wavelengths.h"
#include "core/sky/analytic/scattering_coefficients.h"
#include "core/sky/analytic/spherical_optical_length.h"

namespace skyrender {

double nielsen_rayleigh_phase_per_sr(double cos_theta) {
  return 3.0 / (14.0 * kPi) * (1.0 + 0.5 * cos_theta * cos_theta);
}

namespace {

constexpr int kTableNodes = 256;
constexpr double kSegmentPiece_m = 20e3;
constexpr int kSegmentMaxPieces = 32;
constexpr double kTablePiece_m = 5e3;
constexpr int kTableMaxPieces = 256;
constexpr double kLongestPath_m = 1e7;

class NielsenModel final : public AtmosphereModel {
 public:
  explicit NielsenModel(const AtmosphereParameters& p) : params_(p) {}

  std::string_view name() const override { return "nielsen"; }

  std::string valid_range() const override {
    return "turbidity >= 1 (Preetham's haze concentration is negative below 0.995); observer altitude 0 m "
           "to the top of the atmosphere; any sun zenith (black sky once the sun is below the observer's "
           "geometric horizon: no twilight)";
  }

  std::optional<std::string> refuse(const SkyConditions& c) const override {
    if (!std::isfinite(params_.turbidity) || params_.turbidity < 1.0)
      return "nielsen: turbidity must be >= 1 (Preetham's haze concentration is negative below T = 0.995)";
    if (!std::isfinite(c.sun_zenith_rad)) return "nielsen: sun zenith is not finite";
    if (!std::isfinite(c.observer_altitude_m) || c.observer_altitude_m < 0.0 ||
        c.observer_altitude_m > params_.top_radius_m - params_.ground_radius_m)
      return "nielsen: observer altitude must be between 0 m and the top of the atmosphere";
    return std::nullopt;
  }

  bool prepare(const SkyConditions& c) override {
    if (prepared_ && c == conditions_) return false;
    prepared_ = true;
    conditions_ = c;
    ++rebuild_count_;

    const double T = std::max(1.0, params_.turbidity);
    const double R = params_.ground_radius_m, Rt = params_.top_radius_m;
    r0_m_ = std::clamp(R + c.observer_altitude_m, R, Rt);
    mu_horizon_ = -std::sqrt(std::max(0.0, 1.0 - (R / r0_m_) * (R / r0_m_)));
    density_R_at_observer_ = std::exp(-(r0_m_ - R) / params_.rayleigh_scale_height_m);
    density_M_at_observer_ = std::exp(-(r0_m_ - R) / params_.aerosol_scale_height_m);
    sun_dir_ = {std::sin(c.sun_zenith_rad), 0.0, std::cos(c.sun_zenith_rad)};
    const double mu_s = sun_dir_.z;

    for (std::size_t i = 0; i < kRgbChannels; ++i) {
      beta_R_per_m_[i] = rayleigh_beta_from_refractive_index_per_m(kRgbWavelengths_nm[i]);
      beta_M_per_m_[i] = mie_beta_from_turbidity_per_m(T, kRgbWavelengths_nm[i]);
    }

    // Optical lengths over mu, above and below the observer's horizon.
    for (int i = 0; i < kTableNodes; ++i) {
      const double x = static_cast<double>(i) / (kTableNodes - 1);
      sky_table_[i] = lengths_to_boundary(r0_m_, mu_horizon_ + x * x * (1.0 - mu_horizon_), /*to_ground=*/false);
      ground_table_[i] = lengths_to_boundary(r0_m_, mu_horizon_ - x * x * (mu_horizon_ + 1.0), /*to_ground=*/true);
    }

    // The sun at the observer and at the ground (RECONSTRUCTED, see the file comment).
    const ChannelValues& e0 = extraterrestrial_irradiance_at_rgb_W_m2_nm();
    const ChannelValues& k = rgb_per_spectral_unit();
    const bool sun_up_here = mu_s >= mu_horizon_;
    const bool sun_up_at_ground = mu_s >= 0.0;
    const OpticalLengths to_sun = sun_up_here ? lengths_to_boundary(r0_m_, mu_s, false) : OpticalLengths{};
    const OpticalLengths to_sun_ground = sun_up_at_ground ? lengths_to_boundary(R, mu_s, false) : OpticalLengths{};
    for (std::size_t i = 0; i < kRgbChannels; ++i) {
      const double here = std::exp(-(beta_R_per_m_[i] * to_sun.rayleigh_m + beta_M_per_m_[i] * to_sun.mie_m));
      const double ground = std::exp(-(beta_R_per_m_[i] * to_sun_ground.rayleigh_m + beta_M_per_m_[i] * to_sun_ground.mie_m));
      sun_rgb_[i] = sun_up_here ? k[i] * e0[i] * here : 0.0;
      ground_rgb_[i] = sun_up_at_ground ? params_.ground_albedo / kPi * k[i] * e0[i] * ground * mu_s : 0.0;
    }
    // The batch path's constants in float, formed in double once per frame.
    for (std::size_t i = 0; i < kRgbChannels; ++i) {
      beta_R_f_[i] = static_cast<float>(beta_R_per_m_[i]);
      beta_M_f_[i] = static_cast<float>(beta_M_per_m_[i]);
      rayleigh_weight_[i] = static_cast<float>(beta_R_per_m_[i] / (beta_R_per_m_[i] + beta_M_per_m_[i]) * sun_rgb_[i]);
      mie_weight_[i] = static_cast<float>(beta_M_per_m_[i] / (beta_R_per_m_[i] + beta_M_per_m_[i]) * sun_rgb_[i]);
    }
    for (int i = 0; i < kTableNodes; ++i) {
      sky_table_f_[i][0] = static_cast<float>(sky_table_[i].rayleigh_m), sky_table_f_[i][1] = static_cast<float>(sky_table_[i].mie_m);
      ground_table_f_[i][0] = static_cast<float>(ground_table_[i].rayleigh_m);
      ground_table_f_[i][1] = static_cast<float>(ground_table_[i].mie_m);
    }
    return true;
  }

  Rgb sky_radiance(const glm::dvec3& view) const override {
    const double mu = std::clamp(view.z, -1.0, 1.0);
    if (mu >= mu_horizon_) {
      const double x = std::sqrt((mu - mu_horizon_) / (1.0 - mu_horizon_));
      return light(view, interpolate(sky_table_, x), /*ground=*/false);
    }
    const double x = std::sqrt((mu_horizon_ - mu) / (mu_horizon_ + 1.0));
    return light(view, interpolate(ground_table_, x), /*ground=*/true);
  }

  void sky_radiance_batch(const ViewBatch& views, RgbBatch& radiance) const override {
    const FloatV one(1.0f), mu_h(static_cast<float>(mu_horizon_));
    for (int i = 0; i < views.padded_count(); i += FloatV::kLanes) {
      const FloatV mu = max(min(FloatV::load(views.z + i), one), FloatV(-1.0f));
      const FloatV above = mu >= mu_h;
      // The table coordinate of sky_radiance(), then each lane's two nodes.
      const FloatV x = sqrt(max(select(above, (mu - mu_h) / (one - mu_h), (mu_h - mu) / (mu_h + one)), FloatV(0.0f)));
      const FloatV f = min(x, one) * FloatV(kTableNodes - 1.0f);
      const FloatV node = min(truncate(f), FloatV(kTableNodes - 2.0f)), w = f - node;
      OpticalLengthsV s;
      const float first = node.lane(0);
      if (all(node == FloatV(first)) && (all(above) || !any(above))) {
        // Every lane between the same two nodes of the same table (neighbouring pixels of a tile,
        // usually): the nodes read once. Per lane the same operations as below, the same bits.
        const auto& t = any(above) ? sky_table_f_ : ground_table_f_;
        const int j = static_cast<int>(first);
        s.rayleigh_m = FloatV(t[j][0]) + w * FloatV(t[j + 1][0] - t[j][0]);
        s.mie_m = FloatV(t[j][1]) + w * FloatV(t[j + 1][1] - t[j][1]);
      } else {
        alignas(32) float js[FloatV::kLanes], ws[FloatV::kLanes], sR[FloatV::kLanes], sM[FloatV::kLanes], up[FloatV::kLanes];
        node.store(js), w.store(ws), above.store(up);
        for (int k = 0; k < FloatV::kLanes; ++k) {
          const auto& t = std::bit_cast<std::uint32_t>(up[k]) ? sky_table_f_ : ground_table_f_;
          const int j = static_cast<int>(js[k]);
          sR[k] = t[j][0] + ws[k] * (t[j + 1][0] - t[j][0]);
          sM[k] = t[j][1] + ws[k] * (t[j + 1][1] - t[j][1]);
        }
        s = {FloatV::load(sR), FloatV::load(sM)};
      }
      FloatV fex[3], lin[3];
      scatter(FloatV::load(views.x + i), FloatV::load(views.z + i), s, fex, lin);
      float* out[3] = {radiance.r + i, radiance.g + i, radiance.b + i};
      for (std::size_t c = 0; c < kRgbChannels; ++c)
        (select(above, FloatV(0.0f), FloatV(static_cast<float>(ground_rgb_[c])) * fex[c]) + lin[c]).store(out[c]);
    }
  }

  void segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const override {
    for (int i = 0; i < views.padded_count(); i += FloatV::kLanes) {
      const FloatV mu = max(min(FloatV::load(views.z + i), FloatV(1.0f)), FloatV(-1.0f));
      const FloatV d = min(max(FloatV::load(views.length_m + i), FloatV(0.0f)), FloatV(static_cast<float>(kLongestPath_m)));
      const OpticalLengthsV s = spherical_optical_lengths(
          static_cast<float>(params_.ground_radius_m), static_cast<float>(r0_m_), mu, d,
          static_cast<float>(params_.rayleigh_scale_height_m), static_cast<float>(params_.aerosol_scale_height_m),
          static_cast<float>(kSegmentPiece_m), kSegmentMaxPieces, static_cast<float>(density_R_at_observer_),
          static_cast<float>(density_M_at_observer_));
      FloatV fex[3], lin[3];
      scatter(FloatV::load(views.x + i), FloatV::load(views.z + i), s, fex, lin);
      fex[0].store(transmittance.r + i), fex[1].store(transmittance.g + i), fex[2].store(transmittance.b + i);
      lin[0].store(inscatter.r + i), lin[1].store(inscatter.g + i), lin[2].store(inscatter.b + i);
    }
  }

  SegmentLight segment(const glm::dvec3& view, double length_m) const override {
    // Clamped to [0, 10 000 km]: no path through the atmosphere is longer (NaN maps to 0, an
    // infinite length to the whole ray).
    const double d_m = std::clamp(std::max(0.0, length_m), 0.0, kLongestPath_m);
    const OpticalLengths s = spherical_optical_lengths({params_.ground_radius_m, r0_m_, std::clamp(view.z, -1.0, 1.0)},
                                                       d_m, params_.rayleigh_scale_height_m,
                                                       params_.aerosol_scale_height_m, kSegmentPiece_m, kSegmentMaxPieces,
                                                       density_R_at_observer_, density_M_at_observer_);
    return scatter(view, s);
  }

 private:
  OpticalLengths lengths_to_boundary(double r_m, double mu, bool to_ground) const {
    const double R = params_.ground_radius_m, Rt = params_.top_radius_m;
    double d_m;
    if (to_ground) {
      const double disc = r_m * r_m * (mu * mu - 1.0) + R * R;
      d_m = std::max(0.0, -r_m * mu - std::sqrt(std::max(0.0, disc)));
    } else {
      d_m = std::max(0.0, -r_m * mu + std::sqrt(std::max(0.0, r_m * r_m * (mu * mu - 1.0) + Rt * Rt)));
    }
    return spherical_optical_lengths({R, r_m, mu}, d_m, params_.rayleigh_scale_height_m, params_.aerosol_scale_height_m,
                                     kTablePiece_m, kTableMaxPieces);
  }

  static OpticalLengths interpolate(const std::array<OpticalLengths, kTableNodes>& t, double x) {
    const double f = std::clamp(x, 0.0, 1.0) * (kTableNodes - 1);
    const int i = std::min(kTableNodes - 2, static_cast<int>(f));
    const double w = f - i;
    return {t[i].rayleigh_m + w * (t[i + 1].rayleigh_m - t[i].rayleigh_m), t[i].mie_m + w * (t[i + 1].mie_m - t[i].mie_m)};
  }

  // Fex and Lin of Nielsen's form for the optical lengths s of a path along `view`.
  SegmentLight scatter(const glm::dvec3& view, const OpticalLengths& s) const {
    const double cos_t = glm::dot(view, sun_dir_);
    const double pR = nielsen_rayleigh_phase_per_sr(cos_t);
    const double pM = henyey_greenstein_phase_per_sr(cos_t, params_.aerosol_g);
    float fex[kRgbChannels], lin[kRgbChannels];
    for (std::size_t i = 0; i < kRgbChannels; ++i) {
      // In float with fast_beer_lambert (beer_lambert.h): the pixel is stored in float anyway.
      const double tau = beta_R_per_m_[i] * s.rayleigh_m + beta_M_per_m_[i] * s.mie_m;
      const ExtinctionF e = fast_beer_lambert(static_cast<float>(tau));
      fex[i] = e.transmittance;
      lin[i] = static_cast<float>((beta_R_per_m_[i] * pR + beta_M_per_m_[i] * pM) / (beta_R_per_m_[i] + beta_M_per_m_[i]) *
                                  sun_rgb_[i]) * e.scattered;
    }
    return SegmentLight{Rgb{fex[0], fex[1], fex[2]}, Rgb{lin[0], lin[1], lin[2]}};
  }

  // scatter() on the lanes of FloatV in float.
  void scatter(FloatV view_x, FloatV view_z, const OpticalLengthsV& s, FloatV (&fex)[3], FloatV (&lin)[3]) const {
    const FloatV cos_t = view_x * FloatV(static_cast<float>(sun_dir_.x)) + view_z * FloatV(static_cast<float>(sun_dir_.z));
    const FloatV pR = FloatV(static_cast<float>(3.0 / (14.0 * kPi))) * (FloatV(1.0f) + FloatV(0.5f) * cos_t * cos_t);
    const FloatV pM = henyey_greenstein_phase_per_sr(cos_t, static_cast<float>(params_.aerosol_g));
    for (std::size_t c = 0; c < kRgbChannels; ++c) {
      const ExtinctionLanes<FloatV> e = fast_beer_lambert(FloatV(beta_R_f_[c]) * s.rayleigh_m + FloatV(beta_M_f_[c]) * s.mie_m);
      fex[c] = e.transmittance;
      lin[c] = (FloatV(rayleigh_weight_[c]) * pR + FloatV(mie_weight_[c]) * pM) * e.scattered;
    }
  }

  Rgb light(const glm::dvec3& view, const OpticalLengths& s, bool ground) const {
    const SegmentLight seg = scatter(view, s);
    if (!ground) return seg.inscatter;
    return channels_as_rgb(ground_rgb_) * seg.transmittance + seg.inscatter;
  }

  AtmosphereParameters params_;
  bool prepared_ = false;
  SkyConditions conditions_{};
  double r0_m_ = earth::kGroundRadius_m, mu_horizon_ = 0.0;
  double density_R_at_observer_ = 1.0, density_M_at_observer_ = 1.0;  // exp(-h0 / H)
  glm::dvec3 sun_dir_{0.0, 0.0, 1.0};
  ChannelValues beta_R_per_m_{}, beta_M_per_m_{}, sun_rgb_{}, ground_rgb_{};
  std::array<OpticalLengths, kTableNodes> sky_table_{}, ground_table_{};
  // The batch path's per-frame constants (prepare).
  float beta_R_f_[kRgbChannels]{}, beta_M_f_[kRgbChannels]{};
  float rayleigh_weight_[kRgbChannels]{}, mie_weight_[kRgbChannels]{};  // beta_x / (beta_R + beta_M) * E_sun
  float sky_table_f_[kTableNodes][2]{}, ground_table_f_[kTableNodes][2]{};  // s_R, s_M
};

}  // namespace

std::unique_ptr<AtmosphereModel> make_nielsen_model(const AtmosphereParameters& parameters) {
  return std::make_unique<NielsenModel>(parameters);
}

}  // namespace skyrender
