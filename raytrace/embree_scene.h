#pragma once
// EmbreeScene: an Embree device and a committed scene holding one heightfield, as a triangle
// mesh or as Embree grids. Internal to raytrace/ (TerrainTracer and the raytrace benchmark use
// it); nothing else sees an Embree type.
//
// Vertices are Heightfield::world_position in float, relative to the world origin at the
// terrain centre: within a 200 km patch the coordinates stay below ~1e5 m, where a float's step
// is 8 mm, far below any sample spacing.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include <embree3/rtcore.h>

#include "core/terrain/heightfield.h"
#include "raytrace/terrain_tracer.h"

namespace skyrender {

class EmbreeScene {
 public:
  // Throws InputError when the heightfield cannot make a scene (fewer than 2x2 samples, or the
  // height array does not match the size), RunError when Embree fails.
  EmbreeScene(const Heightfield& terrain, TerrainGeometryKind kind);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene scene() const { return scene_.get(); }
  const TerrainTracerStats& stats() const { return stats_; }

  // Called by Embree before (post = false) and after (post = true) it allocates or frees bytes.
  struct MemoryMonitor {
    std::atomic<std::int64_t> current_bytes{0};
    std::atomic<std::int64_t> peak_bytes{0};
  };
  // The first error Embree reported since the last check (its callback may run on any thread).
  struct ErrorLog {
    std::mutex mutex;
    std::string first;
  };

 private:
  void add_triangle_mesh(const Heightfield& terrain);
  void add_grids(const Heightfield& terrain);
  // Throws RunError with Embree's message if an Embree call since the last check failed.
  void throw_on_device_error(const char* during);

  struct DeviceRelease { void operator()(RTCDevice d) const { rtcReleaseDevice(d); } };
  struct SceneRelease { void operator()(RTCScene s) const { rtcReleaseScene(s); } };

  // Declared first so that it outlives the device, which reports frees to it while releasing.
  MemoryMonitor memory_;
  ErrorLog errors_;
  std::unique_ptr<RTCDeviceTy, DeviceRelease> device_;
  std::unique_ptr<RTCSceneTy, SceneRelease> scene_;
  TerrainTracerStats stats_;
};

}  // namespace skyrender
