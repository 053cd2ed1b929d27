#pragma once
// The frame plan: a camera pose and the sun of one frame -> the per-frame conditions the model
// sees (SkyConditions at the observer). The one place where this is computed, so that `render`,
// `bench` and the Google Benchmarks give a model the same conditions for the same pose and sun.
#include "core/render/frame_renderer.h"
#include "core/scene/flight_path.h"

namespace skyrender {

// The pose, the field of view and the sun's world direction, with the observer's altitude
// (earth::altitude_m of the camera position) and the sun's zenith angle at the observer (the
// angle between the local up and the sun, not the sun's zenith at the terrain centre: on a curved
// Earth the two differ by the arc between them). The atmosphere (turbidity
// included) is not a per-frame condition: the model was built for it.
FrameSetup make_frame_setup(const CameraPose& pose, double vertical_fov_deg, const SunDirection& sun);

}  // namespace skyrender
