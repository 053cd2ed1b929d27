#include "core/sky/model_registry.h"

#include <cstdlib>
#include <filesystem>

#include "core/bake/bake.h"
#include "core/common/error.h"
#include "core/common/text.h"
#include "core/sky/analytic/cie_sky_models.h"
#include "core/sky/analytic/hoffman_preetham_model.h"
#include "core/sky/analytic/hosek_wilkie_model.h"
#include "core/sky/analytic/nielsen_model.h"
#include "core/sky/analytic/preetham_model.h"
#include "core/sky/none_model.h"
#include "core/sky/perez_lut/thesis_model.h"
#include "core/sky/precomputed/precomputed_model.h"
#include "core/sky/reference/reference_model.h"

namespace skyrender {
namespace {

std::unique_ptr<AtmosphereModel> make_reference(const ModelBuildOptions& o) {
  ReferenceModelSettings s;
  s.cache_dir = o.cache_dir.empty() ? default_cache_dir() : o.cache_dir;
  s.scattering_orders = o.settings.scattering_orders;
  return make_reference_model(o.atmosphere, s);
}

// The thesis model reads a baked LUT; a scene may ask for it to be baked first when it is missing
// (model.lut.bake_if_missing), from the shipped grid with the scene's atmosphere.
std::unique_ptr<AtmosphereModel> make_thesis(const ModelBuildOptions& o) {
  ThesisModelSettings s;
  s.lut_path = o.settings.lut.file.empty() ? data_dir() + "/lut/default.lut" : o.settings.lut.file;
  s.interpolation = o.settings.interpolation;
  if (o.settings.lut.bake_if_missing) {
    bake_lut_file_if_missing(s.lut_path, data_dir() + "/lut/default.yaml", o.atmosphere);
  } else if (!std::filesystem::exists(s.lut_path)) {
    throw InputError(s.lut_path + ": no such LUT (bake one with `skyrender bake`, or set model.lut.bake_if_missing)");
  }
  return make_thesis_model(o.atmosphere, s);
}

std::unique_ptr<AtmosphereModel> make_precomputed(const ModelBuildOptions& o) {
  PrecomputedModelSettings s;
  s.cache_dir = o.cache_dir.empty() ? default_cache_dir() : o.cache_dir;
  return make_precomputed_model(o.atmosphere, s);
}

std::string name_list(bool available_only) {
  std::string list;
  for (const ModelEntry& e : model_registry())
    if (!available_only || e.available()) list += (list.empty() ? "" : ", ") + std::string(e.name);
  return list;
}

// The atmosphere keys the analytic models read (what their code takes from AtmosphereParameters):
// the aerosol amount as turbidity, the ground albedo for the ground they show, and what their
// aerial perspective uses (Preetham's: the two scale heights and the aerosol phase's g). The
// reference, precomputed and thesis models honour every key (the thesis LUT refuses an
// atmosphere other than the one it was baked for, except for the turbidity axis).
constexpr AtmosphereKeys kPreethamKeys = kAerosolAmount | kGroundAlbedo | kRayleighScaleHeight | kAerosolScaleHeight | kAerosolG;
constexpr AtmosphereKeys kHoffmanPreethamKeys = kAerosolAmount | kGroundAlbedo | kRayleighScaleHeight | kAerosolG;
constexpr AtmosphereKeys kNielsenKeys = kAerosolAmount | kGroundAlbedo | kRayleighScaleHeight | kAerosolScaleHeight | kAerosolG;

}  // namespace

const std::vector<ModelEntry>& model_registry() {
  static const std::vector<ModelEntry> registry = {
      {"reference", "the spectral solver: 48 wavelengths, all orders, ozone, spherical Earth (the ground truth)",
       "scattering_orders", kAllAtmosphereKeys, make_reference},
      {"thesis", "the seed thesis: Perez fits of the reference at reference altitudes in a LUT, Beer's-law composite",
       "lut.file, lut.bake_if_missing, interpolation", kAllAtmosphereKeys, make_thesis},
      {"hoffman-preetham", "Hoffman & Preetham 2002 (constant density)", "", kHoffmanPreethamKeys,
       [](const ModelBuildOptions& o) { return make_hoffman_preetham_model(o.atmosphere); }},
      {"nielsen", "Nielsen 2003 (altitude-dependent optical depths)", "", kNielsenKeys,
       [](const ModelBuildOptions& o) { return make_nielsen_model(o.atmosphere); }},
      {"preetham", "Preetham, Shirley & Smits 1999 (ground-level sky) with its aerial perspective", "", kPreethamKeys,
       [](const ModelBuildOptions& o) { return make_preetham_model(o.atmosphere); }},
      {"none", "no atmosphere: the object colour, black sky (the speed floor)", "", kNoAtmosphereKeys,
       [](const ModelBuildOptions&) { return make_none_model(); }},
      {"precomputed", "the reference's rays precomputed once per atmosphere into Bruneton's 4D tables, read per pixel", "",
       kAllAtmosphereKeys, make_precomputed},
      {"hosek-wilkie", "Hosek & Wilkie 2012 (ground-level sky, CIE XYZ data) with Preetham's aerial perspective", "", kPreethamKeys,
       [](const ModelBuildOptions& o) { return make_hosek_wilkie_model(o.atmosphere); }},
      {"cie-clear", "CIE S 011 standard clear sky (type 12), Preetham's zenith luminance, with Preetham's aerial perspective", "", kPreethamKeys,
       [](const ModelBuildOptions& o) { return make_cie_clear_model(o.atmosphere); }},
      {"cie-overcast", "Moon & Spencer's overcast sky, Krochmann & Seidl's zenith luminance, haze toward the horizon sky", "", kPreethamKeys,
       [](const ModelBuildOptions& o) { return make_cie_overcast_model(o.atmosphere); }},
  };
  return registry;
}

const ModelEntry& find_model(std::string_view name, std::string_view where) {
  const std::string prefix = where.empty() ? "" : std::string(where) + ": ";
  std::vector<std::string> names;
  for (const ModelEntry& e : model_registry()) {
    if (e.name == name) {
      if (!e.available())
        throw InputError(prefix + "model '" + std::string(name) + "' is not available in this build (available: " + name_list(true) + ")");
      return e;
    }
    names.emplace_back(e.name);
  }
  const std::string near = nearest_name(std::string(name), names);
  throw InputError(prefix + "unknown model '" + std::string(name) + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                   "; models: " + name_list(true));
}

std::vector<std::string> available_model_names() {
  std::vector<std::string> names;
  for (const ModelEntry& e : model_registry())
    if (e.available()) names.emplace_back(e.name);
  return names;
}

std::string model_help_text() {
  std::string text;
  for (const ModelEntry& e : model_registry()) {
    if (!e.available()) continue;
    std::string name(e.name);
    name.resize(18, ' ');
    text += "  " + name + std::string(e.summary) + "\n";
  }
  return text;
}

std::unique_ptr<AtmosphereModel> make_model(std::string_view name, const ModelBuildOptions& options) {
  return find_model(name).make(options);
}

std::string data_dir() {
  if (const char* d = std::getenv("SKYRENDER_DATA_DIR"); d && *d) return d;
  return SKYRENDER_CONFIGS_DIR;
}

std::string default_cache_dir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (std::filesystem::path(x) / "skyrender").string();
  if (const char* h = std::getenv("HOME"); h && *h) return (std::filesystem::path(h) / ".cache" / "skyrender").string();
  return "cache";
}

}  // namespace skyrender
