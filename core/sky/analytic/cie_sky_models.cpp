// The CIE standard clear sky (type 12) and the Moon & Spencer overcast sky. Both are luminance
// distributions relative to the zenith (cie_sky_models.h has the formulas); what makes them a sky
// model here, each next to its choice:
//
// cie-clear
// * Zenith luminance: Preetham, Shirley & Smits 1999 (preetham_sky.h), with the atmosphere's
//   turbidity, Y_z = 1000 ((4.0453 T - 4.9710) tan(chi) - 0.2155 T + 2.4192) cd m^-2: the one clear-
//   sky zenith formula the project already has and tests, in the same turbidity as the aerial
//   perspective; refused where it is <= 0 (T < 1.118 with a high sun).
// * Chromaticity: Preetham's zenith chromaticity (x_z, y_z) at the same turbidity and sun, held over
//   the whole dome (the CIE distribution is of luminance only): a blue sky, brighter toward the sun
//   and the horizon but of one colour.
// * Sun: 0..90 deg from the zenith; below the horizon refused (the standard skies are daylight
//   distributions). Turbidity >= 1 (the aerial perspective's beta_M is negative below 0.995).
//
// cie-overcast
// * Zenith luminance: L_z = 9 E_h / (7 pi), E_h = 300 + 21000 sin(h) lx, the overcast diffuse
//   horizontal illuminance of Krochmann & Seidl 1974 (Lighting Research & Technology 6, quoted so in
//   the daylighting literature), and 7 pi / 9 the integral of (1 + 2 cos Z) / 3 cos Z over the
//   hemisphere (tested by quadrature). Refused below the horizon (E_h < 0 from h = -0.82 deg).
// * Chromaticity: D65 (x, y) = (0.3127, 0.3290), the CIE's daylight standard, over the dome; the
//   sun is behind the cloud and does not enter the distribution (it enters only E_h).
//
// Both
// * Observer altitude 0..2 km, refused above: the distributions are of skies measured from the
//   ground; for the overcast sky the observer must also be under the cloud deck, whose base is
//   typically below 2 km for the low stratus of a CIE overcast sky. The bound is a judgement.
// * Views between the horizontal and the geometric horizon hold the horizon value (Z = 90 deg,
//   the view's own gamma), as `preetham` does. Below the geometric horizon: the ground, Lambertian
//   with the scene's albedo, seen through the aerial perspective up to the ground; clear: lit by
//   Preetham's sun and by this sky integrated over the upper hemisphere in prepare(); overcast: by
//   its sky only, E_h.
// * Aerial perspective: the same choice as hosek-wilkie (hosek_wilkie_model.cpp): Preetham's
//   (preetham_aerial_perspective.h) with the atmosphere's turbidity. For cie-overcast only its
//   extinction; its in-scatter is the overcast sky's own horizon luminance, (1 - tau) L(Z = 90 deg):
//   under a uniform deck there is no direct sun to scatter, and a long horizontal path's radiance
//   tends to the horizon sky's, so far terrain fades into the horizon seamlessly.
#include "core/sky/analytic/cie_sky_models.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

#include "core/common/fast_angles.h"
#include "core/common/fast_exp.h"
#include "core/common/math_constants.h"
#include "core/sky/analytic/preetham_aerial_perspective.h"
#include "core/sky/analytic/preetham_sky.h"
#include "core/sky/analytic/sun_angle_lanes.h"
#include "core/spectral/color.h"

namespace skyrender {
namespace {
constexpr double kA = -1.0, kB = -0.32, kC = 10.0, kD = -3.0, kE = 0.45;  // CIE S 011, type 12
constexpr double kD65x = 0.3127, kD65y = 0.3290;
}  // namespace

double cie_clear_gradation(double cos_view_zenith) {
  // b < 0: exp(b / cos Z) -> 0 at the horizon, the exact limit; held below it.
  if (cos_view_zenith <= 0.0) return 1.0;
  return 1.0 + kA * std::exp(kB / cos_view_zenith);
}

double cie_clear_indicatrix(double angle_rad) {
  const double c = std::cos(angle_rad);
  return 1.0 + kC * (std::exp(kD * angle_rad) - std::exp(kD * 0.5 * kPi)) + kE * c * c;
}

double cie_clear_relative_luminance(double cos_view_zenith, double gamma_rad, double sun_zenith_rad) {
  return cie_clear_indicatrix(gamma_rad) * cie_clear_gradation(cos_view_zenith) /
         (cie_clear_indicatrix(sun_zenith_rad) * cie_clear_gradation(1.0));
}

double cie_overcast_relative_luminance(double cos_view_zenith) { return (1.0 + 2.0 * std::max(0.0, cos_view_zenith)) / 3.0; }

double cie_overcast_zenith_luminance_cd_m2(double sun_zenith_rad) {
  const double E_h_lx = 300.0 + 21000.0 * std::sin(0.5 * kPi - sun_zenith_rad);
  return 9.0 * E_h_lx / (7.0 * kPi);
}

namespace {

Rgb rgb_of_unit_luminance(double x, double y) {
  const Rgb c = to_linear_srgb(to_xyz(Yxy{1.0, x, y}));
  return Rgb{std::max(0.0f, c.r), std::max(0.0f, c.g), std::max(0.0f, c.b)};
}

// What both share: the conditions' checks, the aerial perspective, the ground, the batch loop.
class CieSky : public AtmosphereModel {
 public:
  explicit CieSky(const AtmosphereParameters& p) : params_(p) {}

  std::optional<std::string> refuse(const SkyConditions& c) const override {
    const std::string n(name());
    const double T = params_.turbidity;
    if (!std::isfinite(c.sun_zenith_rad) || !std::isfinite(c.observer_altitude_m) || !std::isfinite(T))
      return n + ": non-finite conditions";
    if (c.sun_zenith_rad < 0.0 || c.sun_zenith_rad > 0.5 * kPi)
      return n + ": the sun must be above the horizon (sun zenith 0..90 deg): a daylight distribution";
    if (c.observer_altitude_m < 0.0) return n + ": observer altitude must be >= 0 m";
    if (c.observer_altitude_m > kCieSkyMaxObserverAltitude_m) return n + ": " + altitude_reason();
    if (T < 1.0) {
      std::ostringstream s;
      s << n << ": turbidity " << T << " < 1 (the aerial perspective's aerosol coefficient is negative below 0.995)";
      return s.str();
    }
    return refuse_more(c);
  }

  bool prepare(const SkyConditions& c) override {
    if (prepared_ && c == conditions_) return false;
    prepared_ = true;
    conditions_ = c;
    ++rebuild_count_;
    T_ = std::max(1.0, std::isfinite(params_.turbidity) ? params_.turbidity : 3.0);
    ts_ = std::clamp(std::isfinite(c.sun_zenith_rad) ? c.sun_zenith_rad : 0.0, 0.0, 0.5 * kPi);
    sun_dir_ = {std::sin(ts_), 0.0, std::cos(ts_)};
    ap_.prepare(params_, T_, ts_, std::isfinite(c.observer_altitude_m) ? c.observer_altitude_m : 0.0);
    prepare_sky();
    const double albedo = std::clamp(std::isfinite(params_.ground_albedo) ? params_.ground_albedo : 0.0, 0.0, 1.0);
    ground_ = ground_irradiance() * static_cast<float>(albedo / kPi);
    return true;
  }

  Rgb sky_radiance(const glm::dvec3& view) const override {
    if (view.z >= ap_.mu_horizon()) return colour_ * static_cast<float>(luminance_cd_m2(view));
    const SegmentLight seg = segment(view, ap_.distance_to_ground_m(view.z));
    return ground_ * seg.transmittance + seg.inscatter;
  }

  void sky_radiance_batch(const ViewBatch& views, RgbBatch& radiance) const override {
    const float mu_h = static_cast<float>(ap_.mu_horizon());
    for (int i = 0; i < views.padded_count(); i += FloatV::kLanes) {
      const FloatV x = FloatV::load(views.x + i), y = FloatV::load(views.y + i), z = FloatV::load(views.z + i);
      const FloatV L = luminance_cd_m2(x, y, z);
      (L * FloatV(colour_.r)).store(radiance.r + i);
      (L * FloatV(colour_.g)).store(radiance.g + i);
      (L * FloatV(colour_.b)).store(radiance.b + i);
      if (!any(z < FloatV(mu_h))) continue;
      for (int k = 0; k < FloatV::kLanes; ++k)
        if (views.z[i + k] < mu_h) radiance.set(i + k, sky_radiance(glm::dvec3(views.x[i + k], views.y[i + k], views.z[i + k])));
    }
  }

  SegmentLight segment(const glm::dvec3& view, double length_m) const override { return ap_.segment(view, length_m); }
  void segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const override {
    ap_.segment_batch(views, transmittance, inscatter);
  }

 protected:
  virtual std::string altitude_reason() const = 0;
  virtual std::optional<std::string> refuse_more(const SkyConditions&) const { return std::nullopt; }
  // Sets colour_ (Rgb of 1 cd m^-2) and the distribution's per-frame constants.
  virtual void prepare_sky() = 0;
  // The ground's irradiance (Rgb units: lux per channel).
  virtual Rgb ground_irradiance() const = 0;
  // Luminance (cd m^-2) of a view above the geometric horizon (Z clamped to 90 deg), in double and
  // on FloatV lanes (views of sun-frame x, y, z).
  virtual double luminance_cd_m2(const glm::dvec3& view) const = 0;
  virtual FloatV luminance_cd_m2(FloatV x, FloatV y, FloatV z) const = 0;

  // E_sky = int L cos(theta) dOmega over the upper hemisphere (midpoint rule, 32 x 64; symmetric in
  // azimuth about the sun), cd m^-2 sr = lx.
  double sky_illuminance_lx() const {
    constexpr int kTheta = 32, kPhi = 64;
    const double dtheta = 0.5 * kPi / kTheta, dphi = kPi / kPhi;
    double E = 0.0;
    for (int a = 0; a < kTheta; ++a) {
      const double th = (a + 0.5) * dtheta;
      for (int b = 0; b < kPhi; ++b) {
        const double ph = (b + 0.5) * dphi;
        E += luminance_cd_m2({std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)}) * 2.0 * std::cos(th) *
             std::sin(th) * dtheta * dphi;
      }
    }
    return E;
  }

  AtmosphereParameters params_;
  bool prepared_ = false;
  SkyConditions conditions_{};
  double T_ = 3.0, ts_ = 0.0;
  glm::dvec3 sun_dir_{0.0, 0.0, 1.0};
  PreethamAerialPerspective ap_;
  Rgb colour_{}, ground_{};
};

class CieClearModel final : public CieSky {
 public:
  using CieSky::CieSky;
  std::string_view name() const override { return "cie-clear"; }
  std::string valid_range() const override {
    return "a ground-level clear sky (CIE S 011 type 12): observer altitude 0..2 km; sun zenith 0..90 deg; turbidity "
           ">= 1 where Preetham's zenith luminance is > 0 (above about 1.12 with a high sun)";
  }

 private:
  std::string altitude_reason() const override {
    return "a ground-level sky (the CIE distributions are measured from the ground): observer altitude above 2 km is outside it";
  }
  std::optional<std::string> refuse_more(const SkyConditions& c) const override {
    if (preetham_zenith_luminance_kcd_m2(params_.turbidity, c.sun_zenith_rad) <= 0.0)
      return "cie-clear: Preetham's zenith luminance is <= 0 at this turbidity and sun (T < 1.118 with a high sun)";
    const double x = preetham_zenith_x(params_.turbidity, c.sun_zenith_rad), y = preetham_zenith_y(params_.turbidity, c.sun_zenith_rad);
    if (!(x > 0.0 && y > 0.0 && x + y < 1.0)) return "cie-clear: Preetham's zenith chromaticity is not a colour at this turbidity and sun";
    return std::nullopt;
  }
  void prepare_sky() override {
    zenith_cd_m2_ = std::max(0.0, 1000.0 * preetham_zenith_luminance_kcd_m2(T_, ts_));
    const double x = preetham_zenith_x(T_, ts_), y = preetham_zenith_y(T_, ts_);
    colour_ = (x > 0.0 && y > 0.0 && x + y < 1.0) ? rgb_of_unit_luminance(x, y) : rgb_of_unit_luminance(kD65x, kD65y);
    scale_cd_m2_ = zenith_cd_m2_ / (cie_clear_indicatrix(ts_) * cie_clear_gradation(1.0));
    scale_f_ = static_cast<float>(scale_cd_m2_);
  }
  Rgb ground_irradiance() const override {
    const ChannelValues& sun = ap_.sun_rgb();
    const float cos_s = static_cast<float>(std::cos(ts_));
    const Rgb direct{static_cast<float>(sun[0]) * cos_s, static_cast<float>(sun[1]) * cos_s, static_cast<float>(sun[2]) * cos_s};
    return direct + colour_ * static_cast<float>(sky_illuminance_lx());
  }
  double luminance_cd_m2(const glm::dvec3& view) const override {
    // atan2, not acos of the dot: robust to a float view's length (hosek_wilkie_model.cpp, sky()).
    const double gamma = std::atan2(glm::length(glm::cross(view, sun_dir_)), glm::dot(view, sun_dir_));
    return std::max(0.0, scale_cd_m2_ * cie_clear_indicatrix(gamma) * cie_clear_gradation(view.z));
  }
  FloatV luminance_cd_m2(FloatV x, FloatV y, FloatV z) const override {
    const FloatV zero(0.0f), one(1.0f);
    const FloatV cos_gamma = max(min(x * FloatV(static_cast<float>(sun_dir_.x)) + z * FloatV(static_cast<float>(sun_dir_.z)), one), FloatV(-1.0f));
    const FloatV gamma = sun_angle_rad(x, y, z, static_cast<float>(sun_dir_.x), static_cast<float>(sun_dir_.z));
    const FloatV f = one + FloatV(static_cast<float>(kC)) * (fast_exp(FloatV(static_cast<float>(kD)) * gamma) -
                                                             FloatV(static_cast<float>(std::exp(kD * 0.5 * kPi)))) +
                     FloatV(static_cast<float>(kE)) * cos_gamma * cos_gamma;
    // phi(Z): 1 at and below the horizontal (cie_clear_gradation); z -> 0+ gives exp(-inf) = 0 too.
    const FloatV above = z > zero;
    const FloatV phi = select(above, one + FloatV(static_cast<float>(kA)) * fast_exp(FloatV(static_cast<float>(kB)) / select(above, z, one)), one);
    return max(FloatV(scale_f_) * f * phi, zero);
  }

  double zenith_cd_m2_ = 0.0, scale_cd_m2_ = 0.0;
  float scale_f_ = 0.0f;
};

class CieOvercastModel final : public CieSky {
 public:
  using CieSky::CieSky;
  std::string_view name() const override { return "cie-overcast"; }
  std::string valid_range() const override {
    return "a ground-level overcast sky (Moon & Spencer), the observer under the cloud deck: observer altitude 0..2 km; "
           "sun zenith 0..90 deg (daylight: the zenith luminance is Krochmann & Seidl's); turbidity >= 1";
  }

  SegmentLight segment(const glm::dvec3& view, double length_m) const override {
    SegmentLight s = ap_.segment(view, length_m);
    s.inscatter = (Rgb(1.0f) - s.transmittance) * horizon_;
    return s;
  }
  void segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const override {
    ap_.segment_batch(views, transmittance, inscatter);
    const FloatV one(1.0f);
    for (int i = 0; i < views.padded_count(); i += FloatV::kLanes) {
      ((one - FloatV::load(transmittance.r + i)) * FloatV(horizon_.r)).store(inscatter.r + i);
      ((one - FloatV::load(transmittance.g + i)) * FloatV(horizon_.g)).store(inscatter.g + i);
      ((one - FloatV::load(transmittance.b + i)) * FloatV(horizon_.b)).store(inscatter.b + i);
    }
  }

 private:
  std::string altitude_reason() const override {
    return "the observer must be under the cloud deck of a ground-measured overcast sky: observer altitude above 2 km is outside it";
  }
  void prepare_sky() override {
    zenith_cd_m2_ = std::max(0.0, cie_overcast_zenith_luminance_cd_m2(ts_));
    colour_ = rgb_of_unit_luminance(kD65x, kD65y);
    zenith_f_ = static_cast<float>(zenith_cd_m2_);
    horizon_ = colour_ * static_cast<float>(zenith_cd_m2_ / 3.0);
  }
  // E_h = (7 pi / 9) L_z exactly (the quadrature agrees to 1e-3; tested).
  Rgb ground_irradiance() const override { return colour_ * static_cast<float>(7.0 * kPi / 9.0 * zenith_cd_m2_); }
  double luminance_cd_m2(const glm::dvec3& view) const override { return zenith_cd_m2_ * cie_overcast_relative_luminance(view.z); }
  FloatV luminance_cd_m2(FloatV, FloatV, FloatV z) const override {
    return FloatV(zenith_f_) * (FloatV(1.0f) + FloatV(2.0f) * max(z, FloatV(0.0f))) * FloatV(1.0f / 3.0f);
  }

  double zenith_cd_m2_ = 0.0;
  float zenith_f_ = 0.0f;
  Rgb horizon_{};
};

}  // namespace

std::unique_ptr<AtmosphereModel> make_cie_clear_model(const AtmosphereParameters& parameters) {
  return std::make_unique<CieClearModel>(parameters);
}
std::unique_ptr<AtmosphereModel> make_cie_overcast_model(const AtmosphereParameters& parameters) {
  return std::make_unique<CieOvercastModel>(parameters);
}

}  // namespace skyrender
