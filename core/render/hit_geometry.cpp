// Compiled with the models' kernel options (AVX2 where the build has it: SKYRENDER_KERNEL_OPTIONS).
#include "core/render/hit_geometry.h"

#include "core/common/earth.h"
#include "core/common/float_lanes.h"

namespace skyrender {

HitGeometryFrame make_hit_geometry_frame(const glm::dvec3& camera_world, bool curved) {
  const glm::dvec3 q = camera_world - earth::centre();
  const double R = earth::kGroundRadius_m;
  HitGeometryFrame f;
  f.q_x = static_cast<float>(q.x), f.q_y = static_cast<float>(q.y), f.q_z = static_cast<float>(q.z);
  f.q2_minus_R2 = static_cast<float>((q.x * q.x + q.y * q.y) + (q.z - R) * (q.z + R));
  f.curved = curved;
  return f;
}

void hit_geometry_lanes(const HitGeometryFrame& f, const float* dx, const float* dy, const float* dz, const float* t_m, int n,
                        SurfaceLanes& s, float* map_x, float* map_y) {
  const float R = static_cast<float>(earth::kGroundRadius_m);
  const FloatV qx(f.q_x), qy(f.q_y), qz(f.q_z), q2mR2(f.q2_minus_R2), two(2.0f), Rv(R), R2(R * R), zero(0.0f), one(1.0f);
  for (int l = 0; l < n; l += FloatV::kLanes) {
    const FloatV t = FloatV::load(t_m + l);
    const FloatV hx = t * FloatV::load(dx + l), hy = t * FloatV::load(dy + l), hz = t * FloatV::load(dz + l);
    const FloatV sum = q2mR2 + two * (qx * hx + qy * hy + qz * hz) + (hx * hx + hy * hy + hz * hz);
    const FloatV r = sqrt(max(R2 + sum, zero));
    (sum / (Rv + r)).store(s.altitude_m + l);
    const FloatV inv_r = one / r;
    const FloatV px = qx + hx, py = qy + hy, pz = qz + hz;
    (px * inv_r).store(s.up_x + l), (py * inv_r).store(s.up_y + l), (pz * inv_r).store(s.up_z + l);
    if (f.curved) {
      // The far hemisphere has no map point: kept finite (Heightfield::map_coordinates).
      const FloatV k = select(pz > zero, Rv / pz, zero);
      (px * k).store(map_x + l), (py * k).store(map_y + l);
    } else {
      px.store(map_x + l), py.store(map_y + l);
    }
  }
}

void normalise_normals_lanes(SurfaceLanes& s, int n) {
  const FloatV one(1.0f);
  for (int l = 0; l < n; l += FloatV::kLanes) {
    const FloatV x = FloatV::load(s.normal_x + l), y = FloatV::load(s.normal_y + l), z = FloatV::load(s.normal_z + l);
    const FloatV k = one / sqrt(x * x + y * y + z * z);
    (x * k).store(s.normal_x + l), (y * k).store(s.normal_y + l), (z * k).store(s.normal_z + l);
  }
}

}  // namespace skyrender
