#pragma once
// A bench suite (configs/bench/suite.yaml documents every key): the scenes, the models, the
// resolution and the frame counts of one `skyrender bench` run. A scene is one camera pose, one
// sun and one turbidity over the suite's fBm terrain (built once for the whole suite).
//
// Strict like the scene files (core/config/yaml_reader.h): unknown or duplicate keys, wrong
// types and out-of-range values are InputErrors "FILE:LINE:COLUMN: key.path: what was expected".
#include <optional>
#include <string>
#include <vector>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/terrain/heightfield.h"

namespace skyrender {

struct BenchScene {
  std::string name;              // [A-Za-z0-9._-]+, unique: it names the output folder
  double x_m = 0.0, y_m = 0.0;   // map position (east, north) of the camera
  double altitude_m = 1000.0;    // above the ground sphere; must clear the terrain below
  double heading_deg = 0.0;      // clockwise from north; `look: toward-sun | away-from-sun` sets it
  double pitch_deg = 0.0;        // up positive
  double sun_zenith_deg = 45.0;  // at the terrain centre (the observer's differs by curvature)
  double sun_azimuth_deg = 180.0;
  double turbidity = 3.0;        // or aerosol_optical_depth_550; default: the suite atmosphere's amount
  int line = 0, column = 0;      // 1-based position in the suite file, for run-time messages
};

struct BenchSuite {
  std::string source_file;
  int width = 320, height = 180;
  int warmup_frames = 1;          // per scene and model, untimed
  int timed_frames = 5;           // per scene and model; the median is reported
  double vertical_fov_deg = 60.0;
  std::vector<std::string> models;  // default: available_model_names()
  std::string truth = "reference";  // the model errors are measured against
  // Display exposure: nullopt = per scene, from the truth frame's median luminance (docs/bench.md).
  std::optional<double> exposure_ev100;
  std::string display = "sRGB", view = "Tone-mapped";  // of the embedded OCIO config
  AtmosphereParameters atmosphere;  // every scene's, with the scene's turbidity
  FbmSettings terrain;              // the default fBm terrain unless the suite overrides keys
  bool shadows = true;
  std::string cache_dir;            // empty: default_cache_dir()
  std::vector<BenchScene> scenes;
};

BenchSuite load_suite(const std::string& file);
BenchSuite parse_suite(const std::string& yaml_text, const std::string& file);

// "FILE:LINE:COLUMN: scenes[NAME]: what" for errors found after loading (a camera under the terrain).
std::string suite_location(const BenchSuite& suite, const BenchScene& scene);

}  // namespace skyrender
