#pragma once
// ReferenceModel: the `reference` AtmosphereModel (docs/spec/cli.md, "Models"): the spectral solver of the
// reference atmosphere behind the common model interface.
//   * prepare() moves the ViewTable (sky radiance and aerial perspective over all view directions)
//     to the frame's observer when the conditions changed; its nodes are then computed as the
//     frame's look-ups first read them (the directions the camera sees);
//   * sky_radiance() / segment() read the view table (Rgb = spectrum_to_rgb of the spectra);
//   * sky_spectrum() / segment_spectrum() answer exactly (one ray march each, ~10 us).
#include <filesystem>
#include <memory>

#include "core/sky/atmosphere_model.h"
#include "core/radiative/reference_solver.h"
#include "core/radiative/view_table.h"

namespace skyrender {

struct ReferenceModelSettings {
  std::filesystem::path cache_dir;  // precomputed tables; empty = no disk cache
  int scattering_orders = 0;        // 0 = converged
  double resolution_scale = 1.0;    // of the precomputed tables
  ViewTableSizes view_table{};      // of the per-frame table
};

class ReferenceModel : public AtmosphereModel {
 public:
  static constexpr double kMaxAltitude_m = 60e3;
  static constexpr double kMaxSunZenith_deg = 96.0;

  ReferenceModel(const AtmosphereParameters& parameters, const ReferenceModelSettings& settings);

  std::string_view name() const override { return "reference"; }
  std::string valid_range() const override;
  // The solver's version and table settings and a hash of the atmosphere (all but the turbidity,
  // which the frame metadata carries): what makes its answers what they are.
  std::string identity() const override;
  std::optional<std::string> refuse(const SkyConditions& c) const override;
  bool prepare(const SkyConditions& conditions) override;

  Rgb sky_radiance(const glm::dvec3& view_sun_frame) const override;
  SegmentLight segment(const glm::dvec3& view_sun_frame, double length_m) const override;
  std::optional<Spectrum> sky_spectrum(const glm::dvec3& view_sun_frame) const override;
  std::optional<SegmentSpectrum> segment_spectrum(const glm::dvec3& view_sun_frame, double length_m) const override;

  // The solver of the model's atmosphere (built or loaded from the disk cache at the first
  // prepare(), then kept): sky and sun irradiance for the renderer's lighting, spectral answers
  // for any geometry. Valid after prepare().
  const ReferenceSolver& solver() const { return *solver_; }
  // The view table of the last prepare() (nodes computed so far: view_table.h). Valid after prepare().
  const ViewTable& view_table() const { return *view_; }

 private:
  Atmosphere base_;
  ReferenceModelSettings settings_;
  std::unique_ptr<ReferenceSolver> solver_;
  std::unique_ptr<ViewTable> view_;
  std::optional<SkyConditions> last_;
  double r_m_ = 0.0, mu_s_ = 1.0;

  // (r, mu, mu_s, nu) of a sun-frame view direction.
  void geometry(const glm::dvec3& view, double& mu, double& nu) const;
};

std::unique_ptr<AtmosphereModel> make_reference_model(const AtmosphereParameters& parameters,
                                                      const ReferenceModelSettings& settings);

}  // namespace skyrender
