#pragma once
// FrameRenderer: one frame, in two passes over tiles (TBB, one tile per task; every pixel depends
// only on its own inputs, so the bytes do not depend on the thread count):
//   1. ray cast (frame_cast.cpp), 64x8-pixel tiles: primary rays in coherent 4x4 packets against
//      the terrain, the ground sphere analytically (rays that miss the terrain patch but point
//      below the horizon), then occlusion rays toward the sun for lit points (only when shadows
//      are on and the surface faces the sun);
//   2. shade (frame_renderer.cpp), 16x16-pixel tiles: each tile's sky pixels and its object pixels
//      go to the model as one batch each (atmosphere_model.h, ViewBatch); L = L0 * transmittance +
//      inscatter for objects (L0 from the shared Lighting), the model's sky radiance for the sky.
// The passes are timed separately (raycast_ms, shade_ms in fps.csv).
#include <cstdint>
#include <vector>

#include "core/sky/atmosphere_model.h"
#include "core/output/frame_image.h"
#include "core/scene/camera.h"
#include "core/shade/lighting.h"
#include "core/terrain/heightfield.h"
#include "raytrace/terrain_tracer.h"

namespace skyrender {

// What a primary ray met.
enum class HitKind : std::uint8_t { kSky = 0, kTerrain = 1, kGround = 2 };

struct FrameSetup {
  CameraPose pose;
  double vertical_fov_deg = 45.0;
  glm::dvec3 sun_world{0.0, 0.0, 1.0};
  SkyConditions conditions;  // at the observer
};

struct FrameTimes {
  double raycast_ms = 0.0;
  double shade_ms = 0.0;
  std::uint64_t primary_rays = 0, shadow_rays = 0;
  // Pixels whose radiance was not finite and was written as black: a model bug, reported in
  // run.json and asserted zero by the tests; never a NaN in a file.
  std::uint64_t nonfinite_pixels = 0;
};

// The observer's sun frame (atmosphere_model.h): rows map world directions to (x toward the sun's
// azimuth, y, z up).
struct SunFrame {
  glm::dvec3 x, y, z;
  glm::dvec3 to_sun_frame(const glm::dvec3& d) const { return {x.x * d.x + x.y * d.y + x.z * d.z, y.x * d.x + y.y * d.y + y.z * d.z,
                                                              z.x * d.x + z.y * d.y + z.z * d.z}; }
};
SunFrame make_sun_frame(const glm::dvec3& observer_world, const glm::dvec3& sun_world);

class FrameRenderer {
 public:
  // terrain and tracer may be null (a sky-only scene: no BVH is built).
  FrameRenderer(int width, int height, const Heightfield* terrain, const TerrainTracer* tracer, const Lighting& lighting,
                bool shadows, Rgb ground_albedo);

  // Fills image.pixels and the AOV layers allocated in image.aovs (FrameImage::allocate_aovs; an
  // image of another size is replaced by one of the frame's size, without layers).
  FrameTimes render(const FrameSetup& setup, AtmosphereModel& model, FrameImage& image);
  // The ray-cast pass alone (render's first pass): fills hit_kinds() and hit_distances_m().
  FrameTimes cast(const FrameSetup& setup);

  // The last frame's per-pixel hit kinds and distances (for tests and bench masks).
  const std::vector<HitKind>& hit_kinds() const { return kind_; }
  const std::vector<float>& hit_distances_m() const { return t_; }

 private:
  void cast_tile(const PixelDirections& directions, const glm::dvec3& origin, int x0, int y0, int x1, int y1,
                 const glm::dvec3& sun_world, std::uint64_t& shadow_rays);
  // The ray cast's view of the observer, once per tile (frame_cast.cpp).
  struct CastObserver {
    double r_m = 0.0;       // distance from the Earth's centre
    glm::dvec3 up{0.0};     // local vertical, and in float for the horizon test
    glm::vec3 up_f{0.0f};
    float mu_ground_max = 0.0f;  // rays with mu below this may meet the ground sphere
    // A terrain hit at t with t (kMuSlack - mu_f) < ground_bound_m is nearer than the ground
    // sphere: 0.999 h - 1 mm, h the altitude; kMuSlack bounds |mu_f - mu| (~3e-7) with room.
    float ground_bound_m = 0.0f;
    static constexpr float kMuSlack = 1e-6f;
  };
  static void resolve_lane(const RayHitPacket& packet, int lane, const CastObserver& obs, HitKind& kind, float& t_out_m,
                           double& t_m);
  void prefetch_tile_buffers(int x0, int y0, int x1, int y1) const;
  static void resolve_row_of_4(const RayHitPacket& packet, int row, const CastObserver& obs, float* t_m, HitKind* kind,
                               std::uint8_t* lit, double* t_ground_m);
  void shade_tile(const PixelDirections& directions, const glm::dvec3& origin, const SunFrame& frame, const glm::dvec3& sun_world,
                  const AtmosphereModel& model, int x0, int y0, int x1, int y1, FrameImage& image, std::uint64_t& nonfinite) const;

  int width_, height_;
  const Heightfield* terrain_;
  const TerrainTracer* tracer_;
  const Lighting& lighting_;
  bool shadows_;
  Rgb ground_albedo_;
  std::vector<float> t_;           // distance to the hit, m (0 for sky)
  std::vector<HitKind> kind_;
  std::vector<std::uint8_t> lit_;  // 1 when the sun is visible from the hit
};

}  // namespace skyrender
