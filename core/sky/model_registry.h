#pragma once
// The one model registry: every name of docs/spec/cli.md ("Models") with its one-line help, the
// settings it reads, and its factory. The command line (--help, --model), the scene loader
// (model.name), bench suites, `sky`, the renderer and the tests all read this table, so a model
// is added here once (docs/architecture.md, "Adding a model").
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/atmosphere/atmosphere_keys.h"
#include "core/atmosphere/atmosphere_parameters.h"
#include "core/scene/scene.h"
#include "core/sky/atmosphere_model.h"

namespace skyrender {

struct ModelBuildOptions {
  AtmosphereParameters atmosphere;
  ModelSettings settings;    // the scene's model: block (LUT, interpolation, scattering orders)
  std::string cache_dir;     // for precomputed tables; empty: default_cache_dir()
};

struct ModelEntry {
  std::string_view name;      // as on the command line and in scenes
  std::string_view summary;   // one line, for --help and error messages
  std::string_view settings;  // the model: keys it reads besides name ("" for none)
  // The atmosphere: keys it honours (atmosphere_keys.h); the others are ignored, and said to be.
  AtmosphereKeys honours = kAllAtmosphereKeys;
  // Builds the model; empty for a name of the contract that this build does not have yet.
  std::function<std::unique_ptr<AtmosphereModel>(const ModelBuildOptions&)> make;
  bool available() const { return static_cast<bool>(make); }
};

// Every model of the contract, in the contract's order.
const std::vector<ModelEntry>& model_registry();

// The entry of `name`; throws InputError "unknown model 'x' (did you mean 'y'?); models: ..." for
// a name that is not a model, or "... is not available in this build" for one of the contract
// that this build lacks. `where` prefixes the message (e.g. "--model" or "scene.yaml:12:9: model.name").
const ModelEntry& find_model(std::string_view name, std::string_view where = {});

// The names of the models this build can make, in the registry's order.
std::vector<std::string> available_model_names();

// "  name  summary" lines of every model, for --help.
std::string model_help_text();

// Builds the model `name` (find_model's errors for a bad name; the model's own for bad settings).
std::unique_ptr<AtmosphereModel> make_model(std::string_view name, const ModelBuildOptions& options);

// $XDG_CACHE_HOME/skyrender, else $HOME/.cache/skyrender, else ./cache.
std::string default_cache_dir();

// The folder of shipped data (configs/: the default LUT and its bake config): $SKYRENDER_DATA_DIR,
// else the configs/ folder of the source tree the executable was built from.
std::string data_dir();

}  // namespace skyrender
