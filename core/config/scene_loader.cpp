#include "core/config/scene_loader.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/config/atmosphere_block.h"
#include "core/config/yaml_reader.h"
#include "core/sky/model_registry.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;

std::string resolve(const std::string& base_dir, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base_dir) / path).lexically_normal().string();
}

glm::dvec3 read_vec3(YamlMap& m, const std::string& key, double min_z, double max_z) {
  const YAML::Node n = m.node(key);
  if (!n.IsSequence() || n.size() != 3) m.fail_at(n, key, "expected a list of 3 numbers [x_m, y_m, altitude_m]");
  const double lim = 1e7;
  const std::string p = m.key_path(key);
  return {yaml_number(n[0], m.file(), p + "[0]", -lim, lim), yaml_number(n[1], m.file(), p + "[1]", -lim, lim),
          yaml_number(n[2], m.file(), p + "[2] (altitude above the ground sphere, m)", min_z, max_z)};
}

void read_output(YamlMap m, OutputSettings& o) {
  o.dir = m.string("dir", o.dir);
  if (o.dir.empty()) m.fail_at(m.node("dir"), "dir", "expected a folder name, found an empty string");
  if (m.has("formats")) {
    const YAML::Node n = m.node("formats");
    if (!n.IsSequence() || n.size() == 0) m.fail_at(n, "formats", "expected a non-empty list of exr, png");
    ImageFormats formats;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string f = n[i].IsScalar() ? n[i].Scalar() : "";
      if (const auto why = add_image_format(f, formats)) yaml_fail(m.file(), n[i].Mark(), m.key_path("formats") + "[" + std::to_string(i) + "]", *why);
    }
    o.write_exr = formats.exr;
    o.write_png = formats.png;
  }
  o.width = m.integer("width", o.width, kMinFrameSide_px, kMaxFrameSide_px);
  o.height = m.integer("height", o.height, kMinFrameSide_px, kMaxFrameSide_px);
  if (const auto why = frame_size_problem(o.width, o.height)) m.fail_at(m.node("height"), "height", *why);
  o.exr_compression = m.choice("exr_compression", o.exr_compression, {"none", "piz", "zip", "zips", "rle", "dwaa", "b44"});
  o.exr_zip_level = m.integer("exr_zip_level", o.exr_zip_level, 1, 9);
  o.png_compression_level = m.integer("png_compression_level", o.png_compression_level, 0, 9);
  if (m.has("aovs")) {
    const YAML::Node n = m.node("aovs");
    if (!n.IsSequence()) m.fail_at(n, "aovs", std::string("expected a list (possibly empty) of ") + kAovNames);
    AovSet aovs;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string a = n[i].IsScalar() ? n[i].Scalar() : "";
      if (const auto why = add_aov(a, aovs)) yaml_fail(m.file(), n[i].Mark(), m.key_path("aovs") + "[" + std::to_string(i) + "]", *why);
    }
    // The layers are EXR channels: a list without an EXR to hold it is a mistake, not a no-op.
    if (aovs.any() && !o.write_exr) m.fail_at(n, "aovs", "the layers go into the EXR, and output.formats writes no EXR");
    o.aovs = aovs;
  }
  m.finish();
}

FlightKeyframe read_keyframe(YamlMap m) {
  FlightKeyframe k;
  k.time_s = m.number("time_s", 0.0, -1e6, 1e6);
  if (!m.has("position_m")) m.fail_at(YAML::Node(), "position_m", "missing: every keyframe needs position_m [x_m, y_m, altitude_m]");
  k.position_m = read_vec3(m, "position_m", kMinAltitude_m, kMaxAltitude_m);
  const bool has_look = m.has("look_at_m");
  const bool has_angles = m.has("heading_deg") || m.has("pitch_deg");
  if (has_look && has_angles) m.fail_at(m.node("look_at_m"), "look_at_m", "give either look_at_m or heading_deg/pitch_deg, not both");
  if (has_look) {
    k.look_at_m = read_vec3(m, "look_at_m", -1e5, 1e6);
    if (*k.look_at_m == k.position_m) m.fail_at(m.node("look_at_m"), "look_at_m", "the target is the camera position");
  }
  k.heading_deg = m.number("heading_deg", k.heading_deg, -360.0, 360.0);
  k.pitch_deg = m.number("pitch_deg", k.pitch_deg, -90.0, 90.0);
  k.roll_deg = m.number("roll_deg", k.roll_deg, -180.0, 180.0);
  m.finish();
  return k;
}

void read_flight(YamlMap m, FlightSettings& f) {
  f.fps = m.number("fps", f.fps, 1e-3, 1000.0);
  const YAML::Node keys = m.node("keyframes");
  if (!keys || !keys.IsSequence() || keys.size() == 0)
    m.fail_at(keys, "keyframes", "expected a non-empty list of keyframes {time_s, position_m, ...}");
  f.keyframes.clear();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string path = m.key_path("keyframes") + "[" + std::to_string(i) + "]";
    f.keyframes.push_back(read_keyframe(YamlMap(keys[i], path, m.file())));
    if (i > 0 && !(f.keyframes[i].time_s > f.keyframes[i - 1].time_s))
      yaml_fail(m.file(), keys[i].Mark(), path + ".time_s", "keyframe times must increase strictly");
  }
  m.finish();
}

SunKeyframe read_sun_key(YamlMap& m, SunKeyframe k) {
  k.zenith_deg = m.number("zenith_deg", k.zenith_deg, kMinSunZenith_deg, kMaxSunZenith_deg);
  k.azimuth_deg = m.number("azimuth_deg", k.azimuth_deg, -360.0, 720.0);
  return k;
}

void read_sun(YamlMap m, SunSettings& s) {
  s.keyframes.clear();
  if (m.has("keyframes")) {
    if (m.has("zenith_deg") || m.has("azimuth_deg"))
      m.fail_at(m.node("keyframes"), "keyframes", "give either keyframes or a fixed zenith_deg/azimuth_deg, not both");
    const YAML::Node keys = m.node("keyframes");
    if (!keys.IsSequence() || keys.size() == 0) m.fail_at(keys, "keyframes", "expected a non-empty list {time_s, zenith_deg, azimuth_deg}");
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const std::string path = m.key_path("keyframes") + "[" + std::to_string(i) + "]";
      YamlMap km(keys[i], path, m.file());
      SunKeyframe k;
      k.time_s = km.number("time_s", 0.0, -1e6, 1e6);
      k = read_sun_key(km, k);
      km.finish();
      if (i > 0 && !(k.time_s > s.keyframes.back().time_s))
        yaml_fail(m.file(), keys[i].Mark(), path + ".time_s", "keyframe times must increase strictly");
      s.keyframes.push_back(k);
    }
  } else {
    s.keyframes.push_back(read_sun_key(m, SunKeyframe{}));
  }
  m.finish();
}

void read_terrain(YamlMap m, TerrainSettings& t, const std::string& base_dir) {
  const std::string type = m.choice("type", "fbm", {"fbm", "heightmap", "none"});
  t.kind = type == "fbm" ? TerrainKind::kFbm : (type == "heightmap" ? TerrainKind::kHeightmap : TerrainKind::kNone);
  t.shadows = m.boolean("shadows", t.shadows);
  {
    YamlMap f = m.map("fbm");
    t.fbm.seed = static_cast<std::uint64_t>(f.integer("seed", static_cast<int>(t.fbm.seed), 0, 2147483647));
    t.fbm.size_m = f.number("size_m", t.fbm.size_m, 100.0, 2e6);
    t.fbm.samples = f.integer("samples", t.fbm.samples, 3, 8193);
    t.fbm.relief_m = f.number("relief_m", t.fbm.relief_m, 0.0, 20000.0);
    t.fbm.octaves = f.integer("octaves", t.fbm.octaves, 1, 24);
    t.fbm.base_wavelength_m = f.number("base_wavelength_m", t.fbm.base_wavelength_m, 1.0, 1e7);
    t.fbm.persistence = f.number("persistence", t.fbm.persistence, 0.0, 1.0);
    f.finish();
  }
  {
    YamlMap h = m.map("heightmap");
    const YAML::Node file_node = h.node("file");
    t.heightmap.file = resolve(base_dir, h.string("file", ""));
    if (t.kind == TerrainKind::kHeightmap) {
      if (t.heightmap.file.empty()) h.fail_at(file_node, "file", "terrain.type is heightmap: a heightmap file is required");
      if (!fs::exists(t.heightmap.file)) h.fail_at(file_node, "file", "no such file: " + t.heightmap.file);
    }
    t.heightmap.metres_per_texel = h.number("metres_per_texel", t.heightmap.metres_per_texel, 1e-3, 1e5);
    t.heightmap.height_scale_m = h.number("height_scale_m", t.heightmap.height_scale_m, -1e5, 1e5);
    t.heightmap.height_offset_m = h.number("height_offset_m", t.heightmap.height_offset_m, -1e4, 1e5);
    const YAML::Node albedo_node = h.node("albedo_file");
    t.heightmap.albedo_file = resolve(base_dir, h.string("albedo_file", ""));
    if (t.kind == TerrainKind::kHeightmap && !t.heightmap.albedo_file.empty() && !fs::exists(t.heightmap.albedo_file))
      h.fail_at(albedo_node, "albedo_file", "no such file: " + t.heightmap.albedo_file);
    h.finish();
  }
  m.finish();
}

void read_model(YamlMap m, ModelSettings& s, const std::string& base_dir) {
  // The name is checked against the one registry here, with the key's line, before anything
  // is built.
  if (m.has("name")) {
    const YAML::Node n = m.node("name");
    s.name = m.string("name", s.name);
    try {
      find_model(s.name);
    } catch (const InputError& e) {
      m.fail_at(n, "name", e.what());
    }
  }
  {
    YamlMap l = m.map("lut");
    s.lut.file = resolve(base_dir, l.string("file", s.lut.file));
    s.lut.bake_if_missing = l.boolean("bake_if_missing", s.lut.bake_if_missing);
    l.finish();
  }
  const std::string interpolation = m.choice("interpolation", std::string(to_string(s.interpolation)), {"log-luminance", "lagrange"});
  s.interpolation = interpolation == "lagrange" ? AltitudeInterpolation::kLagrange : AltitudeInterpolation::kLogLuminance;
  s.scattering_orders = m.integer("scattering_orders", s.scattering_orders, 0, 50);
  m.finish();
}

void read_colour(YamlMap m, ColourSettings& c, const std::string& base_dir) {
  const YAML::Node cfg = m.node("ocio_config");
  c.ocio_config = resolve(base_dir, m.string("ocio_config", c.ocio_config));
  if (!c.ocio_config.empty() && !fs::exists(c.ocio_config)) m.fail_at(cfg, "ocio_config", "no such file: " + c.ocio_config);
  c.display = m.string("display", c.display);
  c.view = m.string("view", c.view);
  c.exposure_ev100 = m.number("exposure_ev100", c.exposure_ev100, -10.0, 30.0);
  m.finish();
}

}  // namespace


namespace {
Scene read_scene(const YAML::Node& root, const std::string& file);
}

Scene parse_scene(const std::string& yaml_text, const std::string& file) {
  const YAML::Node root = load_one_document(yaml_text, file);
  if (!root || root.IsNull()) throw InputError(file + ": the scene is empty; expected a mapping (see configs/scenes/reference.yaml)");

  try {
    return read_scene(root, file);
  } catch (const YAML::Exception& e) {
    // A yaml-cpp conversion that the strict reader did not foresee is still bad input.
    yaml_fail(file, e.mark, "(value)", e.msg);
  }
}

namespace {
Scene read_scene(const YAML::Node& root, const std::string& file) {
  const std::string base_dir = fs::path(file).parent_path().string();
  Scene s;
  s.source_file = file;
  YamlMap top(root, "", file);
  read_output(top.map("output"), s.output);
  {
    YamlMap cam = top.map("camera");
    s.camera.vertical_fov_deg = cam.number("vertical_fov_deg", s.camera.vertical_fov_deg, 0.1, 179.0);
    cam.finish();
  }
  if (!top.has("flight")) throw InputError(file + ": flight: missing; a scene needs flight.keyframes");
  read_flight(top.map("flight"), s.flight);
  read_sun(top.map("sun"), s.sun);
  read_atmosphere_block(top.map("atmosphere"), s.atmosphere);
  read_terrain(top.map("terrain"), s.terrain, base_dir);
  read_model(top.map("model"), s.model, base_dir);
  read_colour(top.map("colour"), s.colour, base_dir);
  s.cache_dir = top.string("cache_dir", "");
  top.finish();
  return s;
}
}  // namespace

Scene load_scene(const std::string& file) {
  std::string text;
  try {
    text = read_file(file);
  } catch (const InputError&) {
    throw InputError(file + ": cannot read the scene file (does it exist?)");
  }
  return parse_scene(text, file);
}

}  // namespace skyrender
