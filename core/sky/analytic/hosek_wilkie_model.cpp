// Hosek & Wilkie 2012, CIE XYZ version, written from the paper's formula and the published
// coefficients (data/hosek_wilkie/: version 1.4a of the authors' sample implementation, 3-clause
// BSD). Choices, each next to its equation:
//
// Sky. For each channel X, Y, Z of a view at zenith angle theta and angle gamma from the sun:
//   L = L_M F(theta, gamma),
//   F = (1 + p0 exp(p1 / (cos theta + 0.01))) (p2 + p3 exp(p4 gamma) + p5 cos^2 gamma
//       + p6 chi(p8, gamma) + p7 sqrt(cos theta)),
//   chi(g, gamma) = (1 + cos^2 gamma) / (1 + g^2 - 2 g cos gamma)^(3/2).
// Each of p0..p8 and L_M is (1) the quintic Bernstein blend of its six control points over
// s = (elevation / (pi/2))^(1/3), (2) linear in turbidity between the integer turbidities around T,
// (3) linear in ground albedo between the data's albedo 0 and albedo 1 (the published order of
// blending; the three are linear in the control points, so the order does not change the result).
// Units: the data's XYZ are the spectral radiance (W m^-2 sr^-1 nm^-1) integrated against the CIE
// 1931 2 deg colour matching functions, W m^-2 sr^-1; times 683 lm/W, Y is luminance in cd m^-2
// (checked: the zenith at T = 3 with the sun 45 deg high is 2.5 kcd m^-2, in the range of measured
// clear skies, a few kcd m^-2). XYZ -> linear Rec.709 by the project's matrix (core/spectral/color.h);
// a negative channel (out of gamut, or a formula value below 0) is clamped to 0.
// The published blends of p1 stay below 0 (the largest of all blends over s is < 0; tested), so
// exp(p1 / (cos theta + 0.01)) <= 1 down to the horizon, and |p8| <= 0.95, so chi's denominator is
// >= 0.0025: the formula is finite everywhere the model answers.
//
// Conditions (refuse(), valid_range()):
// * Turbidity: the AtmosphereParameters' (the data's range is 1..10; outside it, refused).
// * Ground albedo: the AtmosphereParameters' (0..1, the data's two ends; outside, refused).
// * Sun: above the horizon, sun zenith 0 <= theta_s < 90 deg (the data end at elevation 0 and the
//   model has no twilight); refused otherwise.
// * Observer altitude: 0 .. 2 km. The data are fits of a sea-level observer's sky, with the whole
//   atmosphere above it, and the model has no altitude parameter; it is evaluated unchanged up to
//   the bound and refused above. Why 2 km: there the molecular column above the observer is
//   exp(-2/8) = 78 % of the ground's (it sets most of a clear sky's luminance and its colour) and
//   the sky is still roughly the fitted one; higher, the sky darkens and deepens in colour in a way
//   the fit cannot show, and a sky that looks right but is not would be worse than a refusal. The
//   bound is a judgement, not a published limit.
// * Views between the horizontal and the observer's geometric horizon (an elevated observer): the
//   horizon value (theta = 90 deg) with the view's own gamma, as `preetham` does.
// * Below the geometric horizon: the ground, as `preetham` does: Lambertian with the scene's
//   albedo, lit by Preetham's sun (the aerial perspective's, below) and by this sky integrated over
//   the upper hemisphere in prepare(), seen through the aerial perspective up to the ground.
//
// Aerial perspective (segment): the model has none. Renderers that ship it either have none either
// (Blender's Cycles sky texture, pbrt-v4's sky as an environment light: objects unattenuated) or
// pair it with a separate fog. Unattenuated terrain renders a 100 km mountain range as crisp and
// dark as a near one, so this model carries Preetham's aerial perspective (preetham_aerial_perspective.h,
// the `preetham` model's own, with the same turbidity): distant terrain fades into a haze. Its
// in-scatter is Preetham's, not derived from this sky, so the far terrain and the horizon sky need
// not meet exactly (the same is true of `preetham`).
#include "core/sky/analytic/hosek_wilkie_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

#include "core/common/fast_angles.h"
#include "core/common/fast_exp.h"
#include "core/common/math_constants.h"
#include "core/sky/analytic/preetham_aerial_perspective.h"
#include "core/sky/analytic/sun_angle_lanes.h"
#include "core/spectral/color.h"
#include "hosek_wilkie_data.inc"

namespace skyrender {

double quintic_bernstein_blend(const std::array<double, 6>& P, double s) {
  const double t = 1.0 - s;
  constexpr double kBinomial[6] = {1.0, 5.0, 10.0, 10.0, 5.0, 1.0};
  double sum = 0.0;
  for (int k = 0; k < 6; ++k) {
    double w = kBinomial[k];
    for (int i = 0; i < 5 - k; ++i) w *= t;
    for (int i = 0; i < k; ++i) w *= s;
    sum += w * P[k];
  }
  return sum;
}

double hosek_wilkie_elevation_parameter(double sun_zenith_rad) {
  const double elevation_rad = std::clamp(0.5 * kPi - sun_zenith_rad, 0.0, 0.5 * kPi);
  return std::cbrt(elevation_rad / (0.5 * kPi));
}

namespace {

constexpr int kChannels = 3, kAlbedos = 2, kTurbidities = 10, kControlPoints = 6, kParameters = 9;
constexpr double kLumensPerWatt = 683.0;  // lm W^-1: the data's Y times this is cd m^-2
static_assert(kHosekWilkieXyzCoefficients_rows == kChannels * kAlbedos * kTurbidities * kControlPoints);
static_assert(kHosekWilkieXyzRadiance_rows == kChannels * kAlbedos * kTurbidities * kControlPoints);

// The embedded data indexed [channel][albedo][turbidity - 1][control point] (the CSVs' first four
// columns, in whatever row order).
struct Dataset {
  double p[kChannels][kAlbedos][kTurbidities][kControlPoints][kParameters];
  double radiance[kChannels][kAlbedos][kTurbidities][kControlPoints];
};

const Dataset& dataset() {
  static const Dataset d = [] {
    Dataset t{};
    for (const auto& row : kHosekWilkieXyzCoefficients) {
      const int c = static_cast<int>(row[0]), a = static_cast<int>(row[1]), T = static_cast<int>(row[2]) - 1,
                k = static_cast<int>(row[3]);
      for (int i = 0; i < kParameters; ++i) t.p[c][a][T][k][i] = row[4 + i];
    }
    for (const auto& row : kHosekWilkieXyzRadiance)
      t.radiance[static_cast<int>(row[0])][static_cast<int>(row[1])][static_cast<int>(row[2]) - 1][static_cast<int>(row[3])] = row[4];
    return t;
  }();
  return d;
}

// One channel's blended parameters p0..p8 and L_M (W m^-2 sr^-1).
struct ChannelConfiguration {
  std::array<double, kParameters> p{};
  double radiance_scale = 0.0;
};

// The three blends of the file comment: Bernstein over s at the integer turbidities T0 = floor(T)
// and T0 + 1 and the albedos 0 and 1, then weights (1 - w_T, w_T) and (1 - a, a).
ChannelConfiguration configuration(int channel, double turbidity, double albedo, double s) {
  const Dataset& d = dataset();
  const int T0 = std::clamp(static_cast<int>(std::floor(turbidity)), 1, kTurbidities);
  const int T1 = std::min(T0 + 1, kTurbidities);
  const double wT = std::clamp(turbidity - T0, 0.0, 1.0);
  ChannelConfiguration out;
  const auto add = [&](int a, int T, double weight) {
    if (weight == 0.0) return;
    std::array<double, 6> cp{};
    for (int i = 0; i < kParameters; ++i) {
      for (int k = 0; k < kControlPoints; ++k) cp[k] = d.p[channel][a][T - 1][k][i];
      out.p[i] += weight * quintic_bernstein_blend(cp, s);
    }
    for (int k = 0; k < kControlPoints; ++k) cp[k] = d.radiance[channel][a][T - 1][k];
    out.radiance_scale += weight * quintic_bernstein_blend(cp, s);
  };
  for (int a = 0; a < kAlbedos; ++a) {
    const double wa = a == 0 ? 1.0 - albedo : albedo;
    add(a, T0, wa * (1.0 - wT));
    add(a, T1, wa * wT);
  }
  return out;
}

// F(theta, gamma) of the file comment, cos theta clamped to >= 0 (the horizon value below it) and
// chi's denominator to >= 1e-6 (it is >= 0.0025 for the published data).
double distribution(const std::array<double, kParameters>& p, double cos_theta, double gamma_rad, double cos_gamma) {
  const double ct = std::max(0.0, cos_theta);
  const double cg2 = cos_gamma * cos_gamma;
  const double denominator = std::max(1e-6, 1.0 + p[8] * p[8] - 2.0 * p[8] * cos_gamma);
  const double chi = (1.0 + cg2) / (denominator * std::sqrt(denominator));
  return (1.0 + p[0] * std::exp(p[1] / (ct + 0.01))) *
         (p[2] + p[3] * std::exp(p[4] * gamma_rad) + p[5] * cg2 + p[6] * chi + p[7] * std::sqrt(ct));
}

class HosekWilkieModel final : public AtmosphereModel {
 public:
  explicit HosekWilkieModel(const AtmosphereParameters& p) : params_(p) {}

  std::string_view name() const override { return "hosek-wilkie"; }

  std::string valid_range() const override {
    return "a ground-level sky (the published fits): observer altitude 0..2 km; sun zenith 0..90 deg (the sun above "
           "the horizon); turbidity 1..10 and ground albedo 0..1 (the data's ranges)";
  }

  std::optional<std::string> refuse(const SkyConditions& c) const override {
    const double T = params_.turbidity, a = params_.ground_albedo;
    if (!std::isfinite(c.sun_zenith_rad) || !std::isfinite(c.observer_altitude_m)) return "hosek-wilkie: non-finite conditions";
    if (!std::isfinite(T) || T < 1.0 || T > 10.0) {
      std::ostringstream s;
      s << "hosek-wilkie: turbidity " << T << " is outside the published data's 1..10";
      return s.str();
    }
    if (!std::isfinite(a) || a < 0.0 || a > 1.0) return "hosek-wilkie: ground albedo must be 0..1 (the data's two ends)";
    if (c.sun_zenith_rad < 0.0 || c.sun_zenith_rad >= 0.5 * kPi)
      return "hosek-wilkie: the sun must be above the horizon (sun zenith below 90 deg); the model has no twilight";
    if (c.observer_altitude_m < 0.0) return "hosek-wilkie: observer altitude must be >= 0 m";
    if (c.observer_altitude_m > kHosekWilkieMaxObserverAltitude_m)
      return "hosek-wilkie: a ground-level sky, fitted for an observer at sea level: observer altitude above 2 km is "
             "outside it (the model has no altitude parameter)";
    return std::nullopt;
  }

  bool prepare(const SkyConditions& c) override {
    if (prepared_ && c == conditions_) return false;
    prepared_ = true;
    conditions_ = c;
    ++rebuild_count_;
    // Clamped into the data's domain, so that refused conditions prepared anyway stay finite.
    const double T = std::clamp(std::isfinite(params_.turbidity) ? params_.turbidity : 3.0, 1.0, 10.0);
    const double albedo = std::clamp(std::isfinite(params_.ground_albedo) ? params_.ground_albedo : 0.0, 0.0, 1.0);
    const double ts = std::clamp(std::isfinite(c.sun_zenith_rad) ? c.sun_zenith_rad : 0.0, 0.0, 0.5 * kPi);
    const double s = hosek_wilkie_elevation_parameter(ts);
    for (int ch = 0; ch < kChannels; ++ch) config_[ch] = configuration(ch, T, albedo, s);
    sun_dir_ = {std::sin(ts), 0.0, std::cos(ts)};
    ap_.prepare(params_, T, ts, std::isfinite(c.observer_altitude_m) ? c.observer_altitude_m : 0.0);

    for (int j = 0; j < 3; ++j) {  // the XYZ -> linear sRGB matrix, column by column
      const Rgb column = to_linear_srgb(Xyz{j == 0 ? 1.0 : 0.0, j == 1 ? 1.0 : 0.0, j == 2 ? 1.0 : 0.0});
      for (int r = 0; r < 3; ++r) xyz_to_rgb_[r][j] = column[r];
    }
    for (int ch = 0; ch < kChannels; ++ch) {
      for (int i = 0; i < kParameters; ++i) p_f_[ch][i] = static_cast<float>(config_[ch].p[i]);
      scale_f_[ch] = static_cast<float>(kLumensPerWatt * config_[ch].radiance_scale);
    }

    // Ground irradiance: Preetham's sun E cos(theta_s) plus this sky, E_sky = int L cos(theta) dOmega
    // over the upper hemisphere (midpoint rule, 32 x 64; symmetric in azimuth about the sun).
    const ChannelValues& sun = ap_.sun_rgb();
    double E[3];
    for (int i = 0; i < 3; ++i) E[i] = sun[i] * std::cos(ts);
    constexpr int kTheta = 32, kPhi = 64;
    const double dtheta = 0.5 * kPi / kTheta, dphi = kPi / kPhi;
    for (int a = 0; a < kTheta; ++a) {
      const double th = (a + 0.5) * dtheta;
      for (int b = 0; b < kPhi; ++b) {
        const double ph = (b + 0.5) * dphi;
        const Rgb L = sky({std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)});
        const double w = 2.0 * std::cos(th) * std::sin(th) * dtheta * dphi;  // both azimuth halves
        for (int i = 0; i < 3; ++i) E[i] += L[i] * w;
      }
    }
    ground_ = Rgb{static_cast<float>(albedo / kPi * E[0]), static_cast<float>(albedo / kPi * E[1]),
                  static_cast<float>(albedo / kPi * E[2])};
    return true;
  }

  Rgb sky_radiance(const glm::dvec3& view) const override {
    if (view.z >= ap_.mu_horizon()) return sky(view);
    const SegmentLight seg = ap_.segment(view, ap_.distance_to_ground_m(view.z));
    return ground_ * seg.transmittance + seg.inscatter;
  }

  void sky_radiance_batch(const ViewBatch& views, RgbBatch& radiance) const override {
    const float mu_h = static_cast<float>(ap_.mu_horizon());
    const FloatV zero(0.0f), one(1.0f), sx(static_cast<float>(sun_dir_.x)), sz(static_cast<float>(sun_dir_.z));
    for (int i = 0; i < views.padded_count(); i += FloatV::kLanes) {
      const FloatV x = FloatV::load(views.x + i), y = FloatV::load(views.y + i), z = FloatV::load(views.z + i);
      const FloatV cos_theta = max(z, zero);
      const FloatV cos_gamma = max(min(x * sx + z * sz, one), FloatV(-1.0f));
      const FloatV gamma = sun_angle_rad(x, y, z, static_cast<float>(sun_dir_.x), static_cast<float>(sun_dir_.z));
      const FloatV cg2 = cos_gamma * cos_gamma;
      const FloatV zenith_term = sqrt(cos_theta), inv_ct = one / (cos_theta + FloatV(0.01f));
      FloatV xyz[3] = {zero, zero, zero};
      for (int ch = 0; ch < kChannels; ++ch) {
        const float* p = p_f_[ch];
        const FloatV denominator = max(FloatV(1.0f + p[8] * p[8]) - FloatV(2.0f * p[8]) * cos_gamma, FloatV(1e-6f));
        const FloatV chi = (one + cg2) / (denominator * sqrt(denominator));
        const FloatV F = (one + FloatV(p[0]) * fast_exp(FloatV(p[1]) * inv_ct)) *
                         (FloatV(p[2]) + FloatV(p[3]) * fast_exp(FloatV(p[4]) * gamma) + FloatV(p[5]) * cg2 + FloatV(p[6]) * chi +
                          FloatV(p[7]) * zenith_term);
        xyz[ch] = max(FloatV(scale_f_[ch]) * F, zero);
      }
      float* out[3] = {radiance.r + i, radiance.g + i, radiance.b + i};
      for (int r = 0; r < 3; ++r)
        max(FloatV(xyz_to_rgb_[r][0]) * xyz[0] + FloatV(xyz_to_rgb_[r][1]) * xyz[1] + FloatV(xyz_to_rgb_[r][2]) * xyz[2], zero)
            .store(out[r]);
      // Below the geometric horizon (the ground; rare in a frame): the per-direction form, lane by lane.
      if (!any(z < FloatV(mu_h))) continue;
      for (int k = 0; k < FloatV::kLanes; ++k)
        if (views.z[i + k] < mu_h) radiance.set(i + k, sky_radiance(glm::dvec3(views.x[i + k], views.y[i + k], views.z[i + k])));
    }
  }

  SegmentLight segment(const glm::dvec3& view, double length_m) const override { return ap_.segment(view, length_m); }
  void segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const override {
    ap_.segment_batch(views, transmittance, inscatter);
  }

 private:
  // The sky of the file comment at a view above the horizontal (theta clamped to 90 deg).
  Rgb sky(const glm::dvec3& view) const {
    const double cos_gamma = std::clamp(glm::dot(view, sun_dir_), -1.0, 1.0);
    // atan2 of |v x s| and v . s, not acos(v . s): a view that is a float unit vector is off unit
    // length by ~6e-8, which acos would read as an angle of up to 2.4e-4 rad at the sun and at the
    // anti-solar point (sun_angle_lanes.h).
    const double gamma = std::atan2(glm::length(glm::cross(view, sun_dir_)), glm::dot(view, sun_dir_));
    double xyz[3];
    for (int ch = 0; ch < kChannels; ++ch)
      xyz[ch] = std::max(0.0, kLumensPerWatt * config_[ch].radiance_scale * distribution(config_[ch].p, view.z, gamma, cos_gamma));
    const Rgb rgb = to_linear_srgb(Xyz{xyz[0], xyz[1], xyz[2]});
    return Rgb{std::max(0.0f, rgb.r), std::max(0.0f, rgb.g), std::max(0.0f, rgb.b)};
  }

  AtmosphereParameters params_;
  bool prepared_ = false;
  SkyConditions conditions_{};
  ChannelConfiguration config_[kChannels]{};
  glm::dvec3 sun_dir_{0.0, 0.0, 1.0};
  PreethamAerialPerspective ap_;
  Rgb ground_{};
  // The batch path's per-frame constants: p0..p8 per channel and 683 L_M.
  float p_f_[kChannels][kParameters]{};
  float scale_f_[kChannels]{};
  float xyz_to_rgb_[3][3]{};
};

}  // namespace

std::unique_ptr<AtmosphereModel> make_hosek_wilkie_model(const AtmosphereParameters& parameters) {
  return std::make_unique<HosekWilkieModel>(parameters);
}

}  // namespace skyrender
