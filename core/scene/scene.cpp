#include "core/scene/scene.h"

#include <cmath>

namespace skyrender {

int Scene::frame_count() const {
  const double t0 = flight.keyframes.front().time_s;
  const double t1 = flight.keyframes.back().time_s;
  // A tiny tolerance so that a duration that is a whole number of frames includes its last frame.
  return static_cast<int>(std::floor((t1 - t0) * flight.fps + 1e-9)) + 1;
}

double Scene::frame_time_s(int frame) const { return flight.keyframes.front().time_s + frame / flight.fps; }

}  // namespace skyrender
