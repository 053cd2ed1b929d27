#pragma once
// The view directions at which a sky map is simulated and fitted.
//
// kThesis271 is the thesis's sky map: the zenith plus view zenith 10..90 deg (true zenith, from
// the local vertical) at azimuths 0, 12, ..., 348 deg. At altitude it does not sample the sky
// between the horizontal and the geometric horizon (5.6 deg at 30 km).
// kDense samples the remapped zenith theta' (perez.h) so that it reaches the geometric horizon
// at every altitude: theta' = 0, 5, ..., 80, 84, 87, 89 deg, at azimuths 0, 7.5, ..., 180 deg
// (the sky of a horizontally uniform atmosphere is symmetric about the sun's vertical plane).
#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace skyrender {

enum class DirectionSet : std::uint32_t { kThesis271 = 0, kDense = 1 };
std::string_view to_string(DirectionSet s);

struct SkyDirection {
  double zenith_rad = 0.0;   // true view zenith angle
  double azimuth_rad = 0.0;  // from the sun's azimuth
};

// The thesis's 271 directions in degrees, as sky sample files write them (`sky --directions
// thesis271`): the one definition of the grid; make_sky_directions(kThesis271) converts it.
struct SkyDirectionDeg {
  double zenith_deg = 0.0, azimuth_deg = 0.0;
};
std::vector<SkyDirectionDeg> thesis271_directions_deg();

// The directions for an observer at altitude_m (kDense depends on the horizon dip).
std::vector<SkyDirection> make_sky_directions(DirectionSet set, double altitude_m);

// Unit vector in the sun frame (atmosphere_model.h): (sin t cos a, sin t sin a, cos t).
glm::dvec3 to_sun_frame(const SkyDirection& d);
// Angle between a view and the sun at zenith angle sun_zenith_rad (in the x-z plane).
double angle_to_sun_rad(const glm::dvec3& view_sun_frame, double sun_zenith_rad);

}  // namespace skyrender
