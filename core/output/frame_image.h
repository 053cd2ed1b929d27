#pragma once
// A rendered frame: scene-linear Rec.709 radiance (cd m^-2 luminance), row-major from the top.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "core/common/rgb.h"

namespace skyrender {

// The frame's AOV layers (written into the EXR beside the beauty, docs/pipeline.md), per pixel in
// the order of `pixels`. A layer not asked for is empty: nothing is allocated, nothing computed,
// nothing written. Radiance in cd m^-2 as the beauty; such that beauty = object * transmittance +
// inscatter on every pixel (sky: object 0, transmittance 0, inscatter the sky radiance).
struct FrameAovs {
  std::vector<float> depth_m;        // distance along the view ray to the hit, m; +inf for sky
  std::vector<Rgb> transmittance;    // of the view ray's segment to the hit; 0 for sky
  std::vector<Rgb> inscatter;        // light scattered into that segment, cd m^-2; sky: the sky radiance
  std::vector<Rgb> object;           // the lit object's radiance before the atmosphere, cd m^-2; 0 for sky
  std::vector<std::uint8_t> hit;     // 0 sky, 1 terrain, 2 ground sphere (HitKind)
  bool any() const { return !depth_m.empty() || !transmittance.empty() || !inscatter.empty() || !object.empty() || !hit.empty(); }
};

struct FrameImage {
  int width = 0, height = 0;
  std::vector<Rgb> pixels;
  FrameAovs aovs;  // empty unless asked for (allocate_aovs)
  FrameImage() = default;
  FrameImage(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h) {}
  // Sizes the layers named to the frame (the others stay empty).
  void allocate_aovs(bool depth, bool transmittance, bool inscatter, bool object, bool hit) {
    const std::size_t n = pixels.size();
    aovs.depth_m.assign(depth ? n : 0, 0.0f);
    aovs.transmittance.assign(transmittance ? n : 0, Rgb(0.0f));
    aovs.inscatter.assign(inscatter ? n : 0, Rgb(0.0f));
    aovs.object.assign(object ? n : 0, Rgb(0.0f));
    aovs.hit.assign(hit ? n : 0, 0);
  }
  // A frame of the same size with the same layers allocated.
  static FrameImage like(const FrameImage& other) {
    FrameImage f(other.width, other.height);
    f.allocate_aovs(!other.aovs.depth_m.empty(), !other.aovs.transmittance.empty(), !other.aovs.inscatter.empty(),
                    !other.aovs.object.empty(), !other.aovs.hit.empty());
    return f;
  }
  Rgb& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  const Rgb& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

// Image metadata: typed attributes, written into EXR headers with their types ("skyrender:" names)
// and as text into PNGs. Never wall-clock values: the same input gives the same bytes.
struct MetadataValue {
  std::string name;
  std::variant<std::string, int, float, std::vector<float>> value;
};
using Metadata = std::vector<MetadataValue>;

}  // namespace skyrender
