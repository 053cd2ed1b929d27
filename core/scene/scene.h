#pragma once
// Scene: everything a render needs, validated. The YAML loader (scene_loader.h) produces it; the
// renderer consumes it. The defaults here are the documented defaults of
// configs/scenes/reference.yaml (a test checks that the two agree).
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/scene/limits.h"
#include "core/sky/perez_lut/altitude_interpolation.h"
#include "core/terrain/heightfield.h"

namespace skyrender {

struct OutputSettings {
  std::string dir = "out";
  bool write_exr = true;
  bool write_png = true;
  int width = 1280;
  int height = 720;
  std::string exr_compression = "zip";  // lossless; smaller and cheaper than piz on rendered frames (docs/performance.md)
  // zip and zips: 1, the fast encoder (core/output/deflate_encoder.h); 2-9, libdeflate at that
  // level (smaller files for more CPU: docs/performance.md, "Writing").
  int exr_zip_level = 1;
  int png_compression_level = 1;        // the same choice for the PNG; 0: stored
  AovSet aovs;  // EXR layers beside the beauty (none by default: the beauty alone, R,G,B)
};

struct CameraSettings {
  double vertical_fov_deg = 45.0;
};

// A flight keyframe. Position and look-at target are map coordinates: x east, y north (metres in
// the tangent plane at the terrain centre) and altitude above the ground sphere.
struct FlightKeyframe {
  double time_s = 0.0;
  glm::dvec3 position_m{0.0, 0.0, 1000.0};
  // Either a look-at target or heading/pitch/roll (degrees; heading clockwise from north, pitch
  // up positive, roll right-wing-down positive), relative to the local horizon at the position.
  std::optional<glm::dvec3> look_at_m;
  double heading_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
};

struct FlightSettings {
  double fps = 24.0;
  std::vector<FlightKeyframe> keyframes;  // at least one, strictly increasing times
};

// The sun's position in the world (the tangent frame at the terrain centre): zenith angle and
// azimuth clockwise from north. The sun is at infinity, so the zenith angle seen by an observer
// elsewhere differs by the curvature of the Earth between them.
struct SunKeyframe {
  double time_s = 0.0;
  double zenith_deg = 45.0;
  double azimuth_deg = 180.0;
};

struct SunSettings {
  std::vector<SunKeyframe> keyframes;  // one: a fixed sun; more: interpolated linearly in angle
};

enum class TerrainKind { kFbm, kHeightmap, kNone };

struct TerrainSettings {
  TerrainKind kind = TerrainKind::kFbm;
  FbmSettings fbm;
  HeightmapSettings heightmap;
  bool shadows = true;  // occlusion rays toward the sun
};

struct LutSettings {
  std::string file;  // empty: the model's default (configs/lut/default.lut)
  bool bake_if_missing = false;
};

struct ModelSettings {
  std::string name = "hoffman-preetham";
  LutSettings lut;                               // thesis
  AltitudeInterpolation interpolation = AltitudeInterpolation::kLogLuminance;  // thesis
  int scattering_orders = 0;                     // reference: 0 = converged
};

struct ColourSettings {
  std::string ocio_config;  // empty: the embedded configs/ocio/config.ocio
  std::string display = "sRGB";
  std::string view = "Tone-mapped";
  // Photographic exposure (ISO 12232 saturation-based): scene luminance L (cd m^-2) maps to
  // display-linear L / (1.2 * 2^ev100); ev100 = 15 is bright sunlight.
  double exposure_ev100 = 13.0;
};

struct Scene {
  std::string source_file;  // for messages
  OutputSettings output;
  CameraSettings camera;
  FlightSettings flight;
  SunSettings sun;
  AtmosphereParameters atmosphere;
  TerrainSettings terrain;
  ModelSettings model;
  ColourSettings colour;
  std::string cache_dir;  // empty: $XDG_CACHE_HOME/skyrender or ~/.cache/skyrender

  // Frame count of the flight: frames at t0 + i / fps up to the last keyframe time.
  int frame_count() const;
  double frame_time_s(int frame) const;
};

}  // namespace skyrender
