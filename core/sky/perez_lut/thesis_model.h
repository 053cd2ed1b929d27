#pragma once
// `thesis`: the seed thesis's sky and aerial-perspective model (thesis-model.md, "Run time").
//
// prepare(): when the altitude, turbidity or sun changed, interpolate each reference layer's
// Perez coefficients and zenith Yxy between the LUT cells around (T, sun zenith) (bilinear in T
// and sun zenith, in the regular parameters (s, b, C, D, E) of perez.h, whose positive-sky set
// is convex; ln Y for the zenith luminance), evaluate the layers' Perez skies on the sky
// texture's directions, interpolate them to the observer's altitude (altitude_interpolation.h),
// convert Yxy -> XYZ -> linear sRGB with the full matrix (the thesis's per-row pseudocode is
// wrong) and desaturate out-of-gamut colours (gamut.h).
// sky_radiance(view): the texture (sky_texture.h). Below the geometric horizon the Perez sky is
// not defined; the model answers the horizon's colour there (the colour the thesis's fog would
// take), and the renderer normally hits terrain first.
// segment(view, d): s = exp(-tau) per channel with tau the Musgrave optical depth of Rayleigh
// plus aerosol (segment_extinction.h), z2 from the exact spherical geometry; transmittance s,
// in-scatter (1 - s) RGB_atm(view) (the thesis's Beer's-law composite).
#include <memory>
#include <string>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/sky/atmosphere_model.h"
#include "core/sky/perez_lut/altitude_interpolation.h"
#include "core/sky/perez_lut/lut.h"
#include "core/sky/perez_lut/segment_extinction.h"
#include "core/sky/perez_lut/sky_texture.h"

namespace skyrender {

struct ThesisModelSettings {
  std::string lut_path;                      // the baked LUT (configs/lut/default.lut is shipped)
  AltitudeInterpolation interpolation = AltitudeInterpolation::kLogLuminance;
};

class ThesisModel final : public AtmosphereModel {
 public:
  // Throws InputError when the LUT was baked for another atmosphere than `atmosphere`.
  ThesisModel(ThesisLut lut, const AtmosphereParameters& atmosphere, AltitudeInterpolation interpolation,
              std::string lut_name);

  std::string_view name() const override { return "thesis"; }
  std::string valid_range() const override;
  // The LUT's identity: its file name, format version, input hash (every input of the bake),
  // checksum and the solver that simulated it ("thesis LUT default.lut v1 input 0x... checksum
  // 0x... from reference v5 ...").
  std::string identity() const override { return identity_; }
  std::optional<std::string> refuse(const SkyConditions& c) const override;
  bool prepare(const SkyConditions& c) override;
  Rgb sky_radiance(const glm::dvec3& view_sun_frame) const override;
  SegmentLight segment(const glm::dvec3& view_sun_frame, double length_m) const override;
  void sky_radiance_batch(const ViewBatch& views, RgbBatch& radiance) const override;
  void segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const override;

  const ThesisLut& lut() const { return lut_; }
  const SkyTexture& texture() const { return texture_; }
  // The observer's sky in Yxy (before RGB and gamut mapping) at one direction, computed directly
  // from the LUT, not from the texture: for tests of the interpolation against the reference.
  Yxy sky_yxy_direct(const glm::dvec3& view_sun_frame) const;

 private:
  std::string identity_;
  struct LayerSky {  // one reference layer's Perez sky for the current (T, sun zenith)
    std::array<PerezGradation, 3> gradation;  // (s, b) per channel (perez.h)
    std::array<PerezCoefficients, 3> perez;   // C, D, E per channel (A, B unused)
    Yxy zenith;
    double dip_rad = 0.0;
    double zenith_c = 1.0;                    // gradation cosine at the zenith
    std::array<double, 3> inv_I_sun{};        // 1 / I(theta_s) per channel
  };
  LayerSky layer_sky(std::size_t layer) const;
  double layer_gradation_cosine(const LayerSky& layer, double observer_remapped_zenith_rad) const;
  Yxy layer_value(const LayerSky& layer, double c, double gamma, double cos_gamma) const;

  ThesisLut lut_;
  AtmosphereParameters atmosphere_;
  AltitudeInterpolation interpolation_;
  std::string lut_name_;
  ExponentialConstituent rayleigh_;

  bool prepared_ = false;
  SkyConditions conditions_;
  double observer_dip_rad_ = 0.0;
  double remap_scale_ = 1.0;   // theta' = theta * remap_scale_
  LayerWeights weights_;
  std::vector<LayerSky> layers_;
  SkyTexture texture_;
  ExponentialConstituent aerosol_;
  std::array<double, 2> ground_density_{};  // exp(-z1 / H) of Rayleigh, aerosol
  std::array<double, 2> inv_h_{};           // 1 / H of Rayleigh, aerosol
  std::array<float, 3> eps0_r_{}, eps0_a_{};  // per channel, m^-1
};

// "observer altitude 0 to 30000 m, turbidity 1.5 to 10, sun zenith 0 to 90 deg (LUT <name>)".
std::string thesis_valid_range(const LutGrid& grid, const std::string& lut_name);

std::unique_ptr<AtmosphereModel> make_thesis_model(const AtmosphereParameters& atmosphere,
                                                   const ThesisModelSettings& settings);

}  // namespace skyrender
