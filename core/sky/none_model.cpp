#include "core/sky/none_model.h"

#include <algorithm>

namespace skyrender {
namespace {

class NoneModel final : public AtmosphereModel {
 public:
  std::string_view name() const override { return "none"; }
  std::string valid_range() const override { return "any conditions (no atmosphere: black sky, transmittance 1)"; }

  bool prepare(const SkyConditions& conditions) override {
    // Nothing depends on the conditions, but the rebuild contract is the same for every model:
    // a change of conditions is a rebuild, a repeat is not.
    if (prepared_ && conditions == last_) return false;
    prepared_ = true;
    last_ = conditions;
    ++rebuild_count_;
    return true;
  }

  // Below the horizon too: without an atmosphere and without a sun model, the ground is the
  // renderer's object (lit by the shared lighting), so the "sky" is black in every direction.
  Rgb sky_radiance(const glm::dvec3&) const override { return Rgb{0.0f}; }
  SegmentLight segment(const glm::dvec3&, double) const override { return SegmentLight{Rgb{1.0f}, Rgb{0.0f}}; }
  void sky_radiance_batch(const ViewBatch& views, RgbBatch& radiance) const override {
    std::fill_n(radiance.r, views.count, 0.0f), std::fill_n(radiance.g, views.count, 0.0f), std::fill_n(radiance.b, views.count, 0.0f);
  }
  void segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const override {
    std::fill_n(transmittance.r, views.count, 1.0f), std::fill_n(transmittance.g, views.count, 1.0f);
    std::fill_n(transmittance.b, views.count, 1.0f);
    std::fill_n(inscatter.r, views.count, 0.0f), std::fill_n(inscatter.g, views.count, 0.0f), std::fill_n(inscatter.b, views.count, 0.0f);
  }

 private:
  bool prepared_ = false;
  SkyConditions last_{};
};

}  // namespace

std::unique_ptr<AtmosphereModel> make_none_model() { return std::make_unique<NoneModel>(); }

}  // namespace skyrender
