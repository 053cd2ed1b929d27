#pragma once
// The geometry of a tile's object hits (terrain, ground sphere) for their lighting, on FloatV
// lanes: from the camera's world position and each hit's distance t along its world direction d,
// the hit's altitude above the ground sphere, its local vertical and its map coordinates.
// In float, relative to the camera, so that no term is the size of the Earth's radius alone:
//   h = t d;  q = camera - Earth's centre;  |q + h|^2 - R^2 = (|q|^2 - R^2) + 2 q . h + h . h = s,
//   altitude = s / (R + r),  r = sqrt(R^2 + s)  (an error of r, ~0.3 m, enters only the sum R + r),
//   up = (q + h) / r;  map point = R (q_x + h_x, q_y + h_y) / (q_z + h_z)  (Heightfield::map_coordinates,
//   the central projection onto the tangent plane; the plane's own point when the terrain is flat).
// |q|^2 - R^2 = 2 R h_c + h_c^2 (h_c the camera's altitude) is computed once in double.
#include <glm/vec3.hpp>

#include "core/shade/lighting.h"

namespace skyrender {

struct HitGeometryFrame {
  float q_x = 0, q_y = 0, q_z = 0;  // camera - Earth's centre, m
  float q2_minus_R2 = 0;           // |q|^2 - R^2, m^2
  bool curved = true;              // map points by the central projection (Heightfield::follow_curvature)
};
HitGeometryFrame make_hit_geometry_frame(const glm::dvec3& camera_world, bool curved);

// Lanes [0, n) (n a multiple of FloatV's width): altitude_m and up_* of `s`, and map_x, map_y.
void hit_geometry_lanes(const HitGeometryFrame& f, const float* dx, const float* dy, const float* dz, const float* t_m, int n,
                        SurfaceLanes& s, float* map_x, float* map_y);

// Lanes [0, n) of s.normal_*: divided by their length.
void normalise_normals_lanes(SurfaceLanes& s, int n);

}  // namespace skyrender
