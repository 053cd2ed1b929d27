#pragma once
// AtmosphereModel: the one interface every sky / aerial-perspective model implements, so that the
// renderer, `skyrender sky`, `skyrender bench` and the tests treat all models alike.
//
// A model answers three questions for an observer at some altitude, with the sun somewhere:
//   1. sky_radiance(view):      radiance arriving along a view direction from the whole sky
//                               (excluding the sun disc). For directions below the observer's
//                               horizon it is what the observer sees there: the ground plus the
//                               light scattered in front of it, as the model defines it.
//   2. segment(view, d):        the aerial perspective of the first d metres of the view ray:
//                               L_observed = L_object * transmittance + inscatter.
//   3. prepare(conditions):     per-frame set-up (sky maps, tables), done once per frame and only
//                               when the conditions changed; never per pixel.
// Questions 1 and 2 also come in batch form (sky_radiance_batch, segment_batch): the renderer asks
// for one tile's sky pixels, or its object pixels, at a time, in float, so that a model's per-pixel
// work runs on four or eight lanes at once (FloatV, core/common/float_lanes.h) instead of one
// virtual call per pixel in double. The batch answers agree with the per-direction ones to float precision (tested per model).
//
// Directions are unit vectors in the *sun frame* of the observer: +z the local zenith, +x the
// horizontal direction of the sun's azimuth, +y = z cross x. The sun is at
// (sin theta_s, 0, cos theta_s). A view's azimuth measured from the sun's (sky sample files) is
// atan2(y, x).
//
// Units: Rgb radiance in linear Rec.709 whose luminance is cd m^-2 (core/common/rgb.h).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/common/float_lanes.h"
#include "core/common/rgb.h"
#include "core/spectral/spectrum.h"

namespace skyrender {

// What changes from frame to frame: the observer and the sun. The atmosphere itself (its aerosol
// amount included) is fixed when a model is built (AtmosphereParameters, one home for it).
struct SkyConditions {
  double observer_altitude_m = 0.0;  // above the ground sphere
  double sun_zenith_rad = 0.0;       // at the observer; may exceed pi/2 (twilight)
  bool operator==(const SkyConditions&) const = default;
};

// Aerial perspective of a segment: L_observed = L_object * transmittance + inscatter.
struct SegmentLight {
  Rgb transmittance{1.0f};
  Rgb inscatter{0.0f};
};

// The same, spectrally (for spectral models only).
struct SegmentSpectrum {
  Spectrum transmittance{1.0};
  Spectrum inscatter{0.0};
};

// A batch of view rays: up to kCapacity unit directions in the sun frame and, for segment
// questions, their lengths (m), in float (the pixel is stored in float), as a structure of arrays
// so that a model can read neighbouring lanes as one vector. `count` lanes are used; pad() copies
// the last used lane into the rest of the last group of kMaxFloatLanes (8), so a loop of four- or
// eight-lane steps over padded_count() lanes never reads garbage (its answers there are not used).
struct ViewBatch {
  static constexpr int kCapacity = 256;  // one 16 x 16 tile of the renderer
  int count = 0;
  alignas(32) float x[kCapacity];
  alignas(32) float y[kCapacity];
  alignas(32) float z[kCapacity];
  alignas(32) float length_m[kCapacity];

  void push(float x_, float y_, float z_, float length_m_) {
    x[count] = x_, y[count] = y_, z[count] = z_, length_m[count] = length_m_;
    ++count;
  }
  int padded_count() const { return (count + kMaxFloatLanes - 1) & ~(kMaxFloatLanes - 1); }
  void pad() {
    if (count == 0) return;
    for (int i = count; i < padded_count(); ++i)
      x[i] = x[count - 1], y[i] = y[count - 1], z[i] = z[count - 1], length_m[i] = length_m[count - 1];
  }
};

// One Rgb per lane of a ViewBatch, structure of arrays.
struct RgbBatch {
  alignas(32) float r[ViewBatch::kCapacity];
  alignas(32) float g[ViewBatch::kCapacity];
  alignas(32) float b[ViewBatch::kCapacity];

  Rgb at(int i) const { return {r[i], g[i], b[i]}; }
  void set(int i, Rgb c) { r[i] = c.r, g[i] = c.g, b[i] = c.b; }
};

class AtmosphereModel {
 public:
  virtual ~AtmosphereModel() = default;

  // The model's name as on the command line (docs/spec/cli.md, "Models").
  virtual std::string_view name() const = 0;

  // A human-readable statement of the range the model is valid or fitted for (printed by
  // `skyrender info` and in refusals).
  virtual std::string valid_range() const = 0;

  // A documented refusal: the reason these conditions are outside what the model can answer, or
  // nullopt when it can. The renderer and `sky` turn a refusal into an exit-2 error.
  virtual std::optional<std::string> refuse(const SkyConditions&) const { return std::nullopt; }

  // Per-frame set-up. Returns true when the model rebuilt its per-frame state (a sky map, a
  // table), false when the conditions were those of the previous call and nothing was done.
  virtual bool prepare(const SkyConditions& conditions) = 0;

  // See the file comment. Only valid after prepare().
  virtual Rgb sky_radiance(const glm::dvec3& view_sun_frame) const = 0;
  virtual SegmentLight segment(const glm::dvec3& view_sun_frame, double length_m) const = 0;

  // The batch forms, lanes [0, views.count) (a model may also fill the padding lanes). The defaults
  // ask the per-direction forms lane by lane, in double; the analytic models and the thesis model
  // override them with FloatV code (four or eight lanes).
  virtual void sky_radiance_batch(const ViewBatch& views, RgbBatch& radiance) const {
    for (int i = 0; i < views.count; ++i) radiance.set(i, sky_radiance(glm::dvec3(views.x[i], views.y[i], views.z[i])));
  }
  virtual void segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const {
    for (int i = 0; i < views.count; ++i) {
      const SegmentLight s = segment(glm::dvec3(views.x[i], views.y[i], views.z[i]), views.length_m[i]);
      transmittance.set(i, s.transmittance);
      inscatter.set(i, s.inscatter);
    }
  }

  // Spectral models (the reference solver) also answer spectrally; the others return nullopt.
  virtual std::optional<Spectrum> sky_spectrum(const glm::dvec3&) const { return std::nullopt; }
  virtual std::optional<SegmentSpectrum> segment_spectrum(const glm::dvec3&, double) const { return std::nullopt; }

  // What identifies the model's data beyond its name (e.g. the LUT's input hash), written into
  // frame metadata and run.json; empty when the name says it all.
  virtual std::string identity() const { return {}; }

  // How many times prepare() has rebuilt state since construction (for tests and run.json).
  std::uint64_t rebuild_count() const { return rebuild_count_; }

 protected:
  std::uint64_t rebuild_count_ = 0;
};

}  // namespace skyrender
