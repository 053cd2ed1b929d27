#pragma once
// `none`: no atmosphere. The object colour passes unchanged (transmittance 1, in-scatter 0) and the
// sky is black. It is the speed floor of a frame: ray casting, shading of the object and writing,
// with nothing spent on the atmosphere (docs/spec/cli.md, "Models").
#include <memory>

#include "core/sky/atmosphere_model.h"

namespace skyrender {

std::unique_ptr<AtmosphereModel> make_none_model();

}  // namespace skyrender
