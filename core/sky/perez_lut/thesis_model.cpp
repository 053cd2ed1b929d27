#include "core/sky/perez_lut/thesis_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "core/common/earth.h"
#include "core/common/error.h"
#include "core/common/text.h"
#include "core/spectral/color.h"
#include "core/sky/perez_lut/atmosphere_hash.h"
#include "core/common/fast_angles.h"
#include "core/common/fast_exp.h"
#include "core/spectral/gamut.h"
#include "core/sky/perez_lut/lut_file.h"
#include "core/sky/perez_lut/musgrave_transparency.h"
#include "core/sky/perez_lut/perez_feasibility.h"
#include "core/sky/perez_lut/sky_directions.h"

namespace skyrender {
namespace {

constexpr double kDeg = kPi / 180.0;

// Where v falls on a strictly increasing axis: axis[i] <= v <= axis[i + 1], fraction t; v is
// clamped to the axis' range.
struct Bracket {
  std::size_t i = 0;
  double t = 0.0;
};
Bracket bracket(const std::vector<double>& axis, double v) {
  if (axis.size() == 1 || v <= axis.front()) return {0, 0.0};
  if (v >= axis.back()) return {axis.size() - 2, 1.0};
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), v) - axis.begin()) - 1;
  return {i, (v - axis[i]) / (axis[i + 1] - axis[i])};
}

}  // namespace

ThesisModel::ThesisModel(ThesisLut lut, const AtmosphereParameters& atmosphere, AltitudeInterpolation interpolation,
                         std::string lut_name)
    : lut_(std::move(lut)),
      atmosphere_(atmosphere),
      interpolation_(interpolation),
      lut_name_(std::move(lut_name)),
      rayleigh_(rayleigh_extinction(atmosphere)) {
  if (lut_.atmosphere_hash != atmosphere_hash(atmosphere))
    throw InputError(lut_name_ + ": the LUT was baked for a different atmosphere than the scene's (re-bake it with "
                     "`skyrender bake` for these atmosphere parameters)");
  if (lut_.cells.size() != lut_.grid.cell_count() || lut_.grid.layer_altitudes_m.empty())
    throw InputError(lut_name_ + ": the LUT's cells do not match its grid");
  char hashes[80];
  std::snprintf(hashes, sizeof hashes, " input 0x%016llx checksum 0x%016llx", static_cast<unsigned long long>(lut_.input_hash),
                static_cast<unsigned long long>(lut_checksum(serialize_lut(lut_))));
  identity_ = "thesis LUT " + std::filesystem::path(lut_name_).filename().string() + " v" + std::to_string(kLutFormatVersion) +
              hashes + " from " + lut_.solver_name + " " + lut_.solver_version;
  layers_.resize(lut_.grid.layer_altitudes_m.size());
}

std::string ThesisModel::valid_range() const { return thesis_valid_range(lut_.grid, lut_name_); }

std::string thesis_valid_range(const LutGrid& g, const std::string& lut_name) {
  return "observer altitude " + format_number(g.layer_altitudes_m.front()) + " to " + format_number(g.layer_altitudes_m.back()) +
         " m, turbidity " + format_number(g.turbidities.front()) + " to " + format_number(g.turbidities.back()) + ", sun zenith " +
         format_number(g.sun_zeniths_deg.front()) + " to " + format_number(g.sun_zeniths_deg.back()) + " deg (LUT " + lut_name + ")";
}

std::optional<std::string> ThesisModel::refuse(const SkyConditions& c) const {
  const LutGrid& g = lut_.grid;
  const double sun_deg = c.sun_zenith_rad / kDeg;
  if (!(c.observer_altitude_m >= g.layer_altitudes_m.front() && c.observer_altitude_m <= g.layer_altitudes_m.back()))
    return "thesis: observer altitude " + format_number(c.observer_altitude_m) + " m is outside the LUT's layers (" + valid_range() + ")";
  if (!(atmosphere_.turbidity >= g.turbidities.front() && atmosphere_.turbidity <= g.turbidities.back()))
    return "thesis: turbidity " + format_number(atmosphere_.turbidity) + " is outside the LUT (" + valid_range() + ")";
  if (!(sun_deg >= g.sun_zeniths_deg.front() && sun_deg <= g.sun_zeniths_deg.back()))
    return "thesis: sun zenith " + format_number(sun_deg) + " deg is outside the LUT (" + valid_range() + ")";
  return std::nullopt;
}

ThesisModel::LayerSky ThesisModel::layer_sky(std::size_t layer) const {
  const LutGrid& g = lut_.grid;
  const Bracket bt = bracket(g.turbidities, atmosphere_.turbidity);
  const double sun_deg = std::clamp(conditions_.sun_zenith_rad / kDeg, g.sun_zeniths_deg.front(), g.sun_zeniths_deg.back());
  const Bracket bs = bracket(g.sun_zeniths_deg, sun_deg);
  LayerSky out;
  out.dip_rad = horizon_dip_rad(g.layer_altitudes_m[layer]);
  out.zenith_c = gradation_cosine(lut_.horizon_mapping, 0.0, out.dip_rad);
  std::array<std::array<double, 5>, 3> q{};  // s, b, C, D, E
  double lnY = 0.0;
  out.zenith = {0.0, 0.0, 0.0};
  const std::size_t nt = g.turbidities.size() > 1 ? 2 : 1, ns = g.sun_zeniths_deg.size() > 1 ? 2 : 1;
  for (std::size_t a = 0; a < nt; ++a)
    for (std::size_t b = 0; b < ns; ++b) {
      const double w = (a ? bt.t : 1.0 - bt.t) * (b ? bs.t : 1.0 - bs.t);
      if (w == 0.0) continue;
      const LutCell& cell = lut_.cell(layer, bt.i + a, bs.i + b);
      for (int ch = 0; ch < 3; ++ch) {
        const PerezCoefficients& k = cell.perez[ch];
        const PerezGradation gr = to_gradation(k.A, k.B, out.zenith_c);
        const double p[5] = {gr.s, gr.b, k.C, k.D, k.E};
        for (int j = 0; j < 5; ++j) q[ch][j] += w * p[j];
      }
      lnY += w * std::log(std::max(cell.zenith_Y_cd_m2, 1e-300));
      out.zenith.x += w * cell.zenith_x;
      out.zenith.y += w * cell.zenith_y;
    }
  out.zenith.Y = std::exp(lnY);
  const double sun_rad = sun_deg * kDeg;
  for (int ch = 0; ch < 3; ++ch) {
    // Blends of feasible cells are feasible (a convex set); the projection only guards rounding.
    out.gradation[ch] = make_gradation_feasible({q[ch][0], q[ch][1]});
    out.perez[ch] = {0.0, 0.0, q[ch][2], q[ch][3], q[ch][4]};
    out.inv_I_sun[ch] = 1.0 / perez_indicatrix(out.perez[ch], sun_rad, std::cos(sun_rad));
  }
  return out;
}

double ThesisModel::layer_gradation_cosine(const LayerSky& layer, double observer_remapped_zenith_rad) const {
  // The gradation is evaluated no lower than the layer's lowest fitted view (its 90 deg ring) and
  // no closer to the horizon than 1 deg: beyond the data the fitted 1 + s h(b, u) is an
  // extrapolation, and for thin high layers (b -> 0, h -> u = 1/c) it grew without bound toward the
  // geometric horizon (1.8e8 cd/m^2 at 12 km, found by the golden high_altitude frame). The sky
  // between that ring and the horizon takes the ring's gradation.
  const double lowest_fitted_c =
      std::max(std::cos(89.0 * kPi / 180.0), gradation_cosine(lut_.horizon_mapping, 0.5 * kPi, layer.dip_rad));
  // The layers are compared at the same remapped zenith: each layer's geometric horizon lines up
  // with the observer's, so the bright band above the horizon is interpolated, not smeared.
  if (lut_.horizon_mapping == HorizonMapping::kRemappedZenith)
    return std::max(lowest_fitted_c, std::cos(std::min(0.5 * kPi, observer_remapped_zenith_rad)));
  const double theta_layer = true_zenith_rad(std::min(0.5 * kPi, observer_remapped_zenith_rad), layer.dip_rad);
  return std::max(lowest_fitted_c, gradation_cosine(HorizonMapping::kCosineOffset, theta_layer, layer.dip_rad));
}

Yxy ThesisModel::layer_value(const LayerSky& L, double c, double gamma, double cos_gamma) const {
  const double u = std::max(0.0, 1.0 / c - 1.0 / L.zenith_c);
  const double zen[3] = {L.zenith.Y, L.zenith.x, L.zenith.y};
  double v[3];
  for (int ch = 0; ch < 3; ++ch)
    v[ch] = zen[ch] * (1.0 + L.gradation[ch].s * gradation_h(L.gradation[ch].b, u)) *
            perez_indicatrix(L.perez[ch], gamma, cos_gamma) * L.inv_I_sun[ch];
  return {v[0], v[1], v[2]};
}

bool ThesisModel::prepare(const SkyConditions& c) {
  if (prepared_ && c == conditions_) return false;
  conditions_ = c;
  prepared_ = true;
  ++rebuild_count_;
  const LutGrid& g = lut_.grid;
  const double h = std::clamp(c.observer_altitude_m, g.layer_altitudes_m.front(), g.layer_altitudes_m.back());
  observer_dip_rad_ = horizon_dip_rad(h);
  remap_scale_ = (0.5 * kPi) / (0.5 * kPi + observer_dip_rad_);
  weights_ = altitude_weights(interpolation_, g.layer_altitudes_m, h);
  for (std::size_t l = weights_.first; l < weights_.first + weights_.count; ++l) layers_[l] = layer_sky(l);

  // The texture: per row the gradation terms, per texel the indicatrix of each active layer.
  const double sun = std::clamp(c.sun_zenith_rad / kDeg, g.sun_zeniths_deg.front(), g.sun_zeniths_deg.back()) * kDeg;
  std::vector<Yxy> values(layers_.size());
  std::vector<std::array<double, 3>> gradation(layers_.size());
  for (int row = 0; row < SkyTexture::kRows; ++row) {
    const double tr = SkyTexture::row_remapped_zenith_rad(row);
    const double theta = tr / remap_scale_;
    for (std::size_t l = weights_.first; l < weights_.first + weights_.count; ++l) {
      const LayerSky& L = layers_[l];
      const double u = std::max(0.0, 1.0 / layer_gradation_cosine(L, tr) - 1.0 / L.zenith_c);
      for (int ch = 0; ch < 3; ++ch)
        gradation[l][ch] = (1.0 + L.gradation[ch].s * gradation_h(L.gradation[ch].b, u)) * L.inv_I_sun[ch];
    }
    const double st = std::sin(theta), ct = std::cos(theta);
    for (int col = 0; col < SkyTexture::kCols; ++col) {
      const double phi = SkyTexture::col_azimuth_rad(col);
      // cos gamma = cos theta cos theta_s + sin theta sin theta_s cos phi (spherical law of cosines).
      const double cos_gamma = std::clamp(ct * std::cos(sun) + st * std::sin(sun) * std::cos(phi), -1.0, 1.0);
      const double gamma = std::acos(cos_gamma);
      for (std::size_t l = weights_.first; l < weights_.first + weights_.count; ++l) {
        const LayerSky& L = layers_[l];
        double v[3];
        const double zen[3] = {L.zenith.Y, L.zenith.x, L.zenith.y};
        for (int ch = 0; ch < 3; ++ch) v[ch] = zen[ch] * gradation[l][ch] * perez_indicatrix(L.perez[ch], gamma, cos_gamma);
        values[l] = {v[0], v[1], v[2]};
      }
      const Yxy yxy = interpolate_layers(interpolation_, weights_, values);
      texture_.at(row, col) = desaturate_into_gamut(to_linear_srgb(to_xyz(yxy)));
    }
  }

  // Segment: the constant parts of the Musgrave optical depth.
  aerosol_ = aerosol_extinction(atmosphere_, atmosphere_.turbidity);
  ground_density_ = {std::exp(-std::max(0.0, c.observer_altitude_m) / rayleigh_.scale_height_m),
                     std::exp(-std::max(0.0, c.observer_altitude_m) / aerosol_.scale_height_m)};
  inv_h_ = {1.0 / rayleigh_.scale_height_m, 1.0 / aerosol_.scale_height_m};
  for (int i = 0; i < 3; ++i) {
    eps0_r_[i] = static_cast<float>(rayleigh_.eps0_per_m[i]);
    eps0_a_[i] = static_cast<float>(aerosol_.eps0_per_m[i]);
  }
  return true;
}

Yxy ThesisModel::sky_yxy_direct(const glm::dvec3& v) const {
  const double theta = std::acos(std::clamp(v.z, -1.0, 1.0));
  const double tr = std::min(0.5 * kPi, theta * remap_scale_);
  const double gamma = angle_to_sun_rad(v, std::clamp(conditions_.sun_zenith_rad / kDeg, lut_.grid.sun_zeniths_deg.front(),
                                                      lut_.grid.sun_zeniths_deg.back()) * kDeg);
  std::vector<Yxy> values(layers_.size());
  for (std::size_t l = weights_.first; l < weights_.first + weights_.count; ++l)
    values[l] = layer_value(layers_[l], layer_gradation_cosine(layers_[l], tr), gamma, std::cos(gamma));
  return interpolate_layers(interpolation_, weights_, values);
}

Rgb ThesisModel::sky_radiance(const glm::dvec3& v) const {
  return texture_.lookup(fast_acos(v.z) * remap_scale_, fast_abs_atan2(v.y, v.x));
}

SegmentLight ThesisModel::segment(const glm::dvec3& v, double length_m) const {
  if (!(length_m > 0.0)) return {};  // zero-length (or meaningless) segment: nothing in between
  // RGB_atm, the colour the segment fades to. Above the horizontal it is the sky map in the view
  // direction (the thesis). Below it the sky map has no answer (the Perez sky stops at the
  // geometric horizon, whose long grazing path is orange under a low sun), and the thesis's
  // choice, the horizon's colour, turned terrain orange: the haze in front of the ground is lit
  // like the sky at the same angle from the horizontal, so the view is mirrored about the local
  // horizontal. Measured on the demo's first frame against `reference`: mean CIEDE2000 17.9
  // with the horizon's colour, 4.9 mirrored (docs/thesis-model.md).
  const Rgb sky = sky_radiance(v.z < 0.0 ? glm::dvec3(v.x, v.y, -v.z) : v);
  if (!std::isfinite(length_m)) return {Rgb{0.0f}, sky};  // an infinite path: all sky
  // z2 - z1 = r(d) - r = (d^2 + 2 r mu d) / (r(d) + r) (earth::radius_along_ray_m, without the
  // cancellation of two 6.4e6 m radii).
  const double r = earth::kGroundRadius_m + std::max(0.0, conditions_.observer_altitude_m);
  const double mu = std::clamp(v.z, -1.0, 1.0);
  const double q = length_m * (length_m + 2.0 * r * mu);
  const double dz = q / (std::sqrt(std::max(0.0, q + r * r)) + r);
  // <rho> = exp(-z1/H) mean_of_exp_over(dz / H) per constituent (musgrave_transparency.h), in
  // float: the transmittance is stored in float anyway.
  const float rho_r = static_cast<float>(ground_density_[0]) * mean_of_exp_over_f(static_cast<float>(dz * inv_h_[0]));
  const float rho_a = static_cast<float>(ground_density_[1]) * mean_of_exp_over_f(static_cast<float>(dz * inv_h_[1]));
  const float d = static_cast<float>(length_m);
  SegmentLight out;
  float s[3];
  for (int i = 0; i < 3; ++i) s[i] = fast_exp(-d * (eps0_r_[i] * rho_r + eps0_a_[i] * rho_a));
  out.transmittance = {s[0], s[1], s[2]};
  out.inscatter = {(1.0f - s[0]) * sky.r, (1.0f - s[1]) * sky.g, (1.0f - s[2]) * sky.b};
  return out;
}

// The batch forms: sky_radiance and segment above, on the lanes of FloatV in float.
void ThesisModel::sky_radiance_batch(const ViewBatch& views, RgbBatch& radiance) const {
  const FloatV remap(static_cast<float>(remap_scale_));
  for (int i = 0; i < views.padded_count(); i += FloatV::kLanes)
    texture_.lookup(fast_acos(FloatV::load(views.z + i)) * remap, fast_abs_atan2(FloatV::load(views.y + i), FloatV::load(views.x + i)),
                    radiance.r + i, radiance.g + i, radiance.b + i);
}

void ThesisModel::segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const {
  const FloatV remap(static_cast<float>(remap_scale_));
  const float r_m = static_cast<float>(earth::kGroundRadius_m + std::max(0.0, conditions_.observer_altitude_m));
  const FloatV r(r_m), r2(r_m * r_m);
  const FloatV rho0_r(static_cast<float>(ground_density_[0])), rho0_a(static_cast<float>(ground_density_[1]));
  const FloatV inv_h_r(static_cast<float>(inv_h_[0])), inv_h_a(static_cast<float>(inv_h_[1]));
  const FloatV zero(0.0f), one(1.0f), infinity(std::numeric_limits<float>::infinity());
  for (int i = 0; i < views.padded_count(); i += FloatV::kLanes) {
    const FloatV z = FloatV::load(views.z + i), d = FloatV::load(views.length_m + i);
    // RGB_atm: the sky map in the view mirrored about the local horizontal (segment's comment).
    alignas(32) float sky[3][FloatV::kLanes];
    texture_.lookup(fast_acos(abs(z)) * remap, fast_abs_atan2(FloatV::load(views.y + i), FloatV::load(views.x + i)), sky[0],
                    sky[1], sky[2]);
    const FloatV empty = !(d > zero), endless = d >= infinity;  // "!" : no depth for d <= 0 or NaN
    // z2 - z1 and <rho> as in segment(), in float.
    const FloatV mu = max(min(z, one), FloatV(-1.0f));
    const FloatV q = d * (d + FloatV(2.0f) * r * mu);
    const FloatV dz = q / (sqrt(max(zero, q + r2)) + r);
    const FloatV rho_r = rho0_r * mean_of_exp_over_f(dz * inv_h_r);
    const FloatV rho_a = rho0_a * mean_of_exp_over_f(dz * inv_h_a);
    float* t_out[3] = {transmittance.r + i, transmittance.g + i, transmittance.b + i};
    float* s_out[3] = {inscatter.r + i, inscatter.g + i, inscatter.b + i};
    for (int c = 0; c < 3; ++c) {
      const FloatV s = fast_exp(-d * (FloatV(eps0_r_[c]) * rho_r + FloatV(eps0_a_[c]) * rho_a));
      const FloatV colour = FloatV::load(sky[c]);
      select(empty, one, select(endless, zero, s)).store(t_out[c]);
      select(empty, zero, select(endless, colour, (one - s) * colour)).store(s_out[c]);
    }
  }
}

std::unique_ptr<AtmosphereModel> make_thesis_model(const AtmosphereParameters& atmosphere,
                                                   const ThesisModelSettings& settings) {
  return std::make_unique<ThesisModel>(read_lut(settings.lut_path), atmosphere, settings.interpolation, settings.lut_path);
}

}  // namespace skyrender
