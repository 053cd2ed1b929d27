// EmbreeScene: device, geometry buffers and the BVH build (embree_scene.h).
#include "raytrace/embree_scene.h"

#include <algorithm>
#include <chrono>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/common/error.h"

namespace skyrender {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Embree's memory monitor callback (rtcSetDeviceMemoryMonitorFunction): bytes > 0 before an
// allocation, < 0 after a free. Returning true lets every allocation proceed.
bool on_memory(void* user, ssize_t bytes, bool /*post*/) {
  auto* m = static_cast<EmbreeScene::MemoryMonitor*>(user);
  const std::int64_t now = m->current_bytes.fetch_add(bytes) + bytes;
  std::int64_t peak = m->peak_bytes.load();
  while (now > peak && !m->peak_bytes.compare_exchange_weak(peak, now)) {
  }
  return true;
}

void on_error(void* user, RTCError code, const char* message) {
  auto* log = static_cast<EmbreeScene::ErrorLog*>(user);
  const std::lock_guard<std::mutex> lock(log->mutex);
  if (log->first.empty()) log->first = "Embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

// Fills a float3 vertex buffer with world positions of all samples, row-major like height_m.
// Each vertex depends only on its sample, so the bytes do not depend on the thread count.
void fill_vertices(const Heightfield& terrain, float* xyz) {
  const double x0_m = -0.5 * terrain.extent_x_m(), y0_m = -0.5 * terrain.extent_y_m();
  tbb::parallel_for(tbb::blocked_range<int>(0, terrain.height), [&](const tbb::blocked_range<int>& rows) {
    for (int j = rows.begin(); j != rows.end(); ++j) {
      for (int i = 0; i < terrain.width; ++i) {
        const std::size_t k = std::size_t(j) * terrain.width + i;
        const glm::dvec3 p = terrain.world_position(x0_m + i * terrain.spacing_m, y0_m + j * terrain.spacing_m,
                                                    terrain.height_m[k]);
        xyz[3 * k + 0] = float(p.x);
        xyz[3 * k + 1] = float(p.y);
        xyz[3 * k + 2] = float(p.z);
      }
    }
  });
}

// The largest grid Embree accepts is 32767 x 32767 vertices (RTCGrid uses 16-bit sizes).
constexpr int kMaxGridVertices = 32767;

}  // namespace

EmbreeScene::EmbreeScene(const Heightfield& terrain, TerrainGeometryKind kind) {
  if (terrain.width < 2 || terrain.height < 2)
    throw InputError("terrain: expected at least 2x2 samples, got " + std::to_string(terrain.width) + "x" +
                     std::to_string(terrain.height));
  if (terrain.height_m.size() != std::size_t(terrain.width) * terrain.height)
    throw InputError("terrain: the height array does not have width x height samples");
  if (std::uint64_t(terrain.width) * std::uint64_t(terrain.height) > 0xffffffffull)
    throw InputError("terrain: too many samples for 32-bit vertex indices");

  const auto t_setup = Clock::now();
  stats_.kind = kind;
  // No device configuration string: in particular no "threads=N", which would cap TBB for the
  // whole process (docs/spec/dependencies.md pitfall 5). Builds run in the caller's TBB arena.
  device_.reset(rtcNewDevice(nullptr));
  if (!device_) throw RunError("Embree: cannot create a device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
  rtcSetDeviceErrorFunction(device_.get(), on_error, &errors_);
  rtcSetDeviceMemoryMonitorFunction(device_.get(), on_memory, &memory_);
  scene_.reset(rtcNewScene(device_.get()));
  // Robust traversal and intersection: without it rays through the grid's vertices and edges
  // fell between the triangles (pixels of the ground sphere inside the terrain; ~10 % of the ray
  // cast's time, docs/raytrace.md, "TerrainTracer").
  rtcSetSceneFlags(scene_.get(), RTC_SCENE_FLAG_ROBUST);
  throw_on_device_error("creating the scene");

  if (kind == TerrainGeometryKind::kTriangles) add_triangle_mesh(terrain);
  else add_grids(terrain);
  throw_on_device_error("setting up the terrain geometry");
  stats_.setup_ms = ms_since(t_setup);

  const auto t_build = Clock::now();
  rtcCommitScene(scene_.get());
  stats_.build_ms = ms_since(t_build);
  throw_on_device_error("building the BVH");

  // Embree reports its geometry buffers (allocated by rtcSetNewGeometryBuffer) to the monitor
  // as well as the BVH, so the monitor's count is the whole scene.
  stats_.memory_bytes = std::uint64_t(std::max<std::int64_t>(0, memory_.current_bytes.load()));
  stats_.peak_memory_bytes = std::uint64_t(std::max<std::int64_t>(0, memory_.peak_bytes.load()));
}

EmbreeScene::~EmbreeScene() = default;

void EmbreeScene::throw_on_device_error(const char* during) {
  const RTCError code = rtcGetDeviceError(device_.get());
  std::string message;
  {
    const std::lock_guard<std::mutex> lock(errors_.mutex);
    message.swap(errors_.first);
  }
  if (code == RTC_ERROR_NONE && message.empty()) return;
  if (message.empty()) message = "Embree error " + std::to_string(int(code));
  throw RunError(std::string("Embree failed while ") + during + ": " + message);
}

// Two triangles per cell, split along the diagonal from (i+1, j) to (i, j+1): the same split
// Embree uses for a quad (v0, v1, v3) + (v2, v3, v1) and so for each cell of a grid, which makes
// both geometry kinds the same surface.
void EmbreeScene::add_triangle_mesh(const Heightfield& terrain) {
  const int w = terrain.width, h = terrain.height;
  RTCGeometry geom = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* xyz = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), std::size_t(w) * h));
  const std::size_t triangles = 2 * std::size_t(w - 1) * (h - 1);
  auto* index = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), triangles));
  if (!xyz || !index) {
    rtcReleaseGeometry(geom);
    throw_on_device_error("allocating the triangle buffers");
    throw RunError("Embree: cannot allocate the triangle buffers");
  }
  fill_vertices(terrain, xyz);
  tbb::parallel_for(tbb::blocked_range<int>(0, h - 1), [&](const tbb::blocked_range<int>& rows) {
    for (int j = rows.begin(); j != rows.end(); ++j) {
      for (int i = 0; i < w - 1; ++i) {
        const unsigned v0 = unsigned(j * w + i), v1 = v0 + 1, v3 = v0 + unsigned(w), v2 = v3 + 1;
        unsigned* t = index + 6 * (std::size_t(j) * (w - 1) + i);
        t[0] = v0; t[1] = v1; t[2] = v3;
        t[3] = v2; t[4] = v3; t[5] = v1;
      }
    }
  });
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene_.get(), geom);
  rtcReleaseGeometry(geom);
  stats_.primitives = triangles;
}

// The vertex buffer as above and as few RTCGrids as Embree's size limit allows (one up to
// 32767 samples a side), adjacent grids sharing their edge row/column of vertices.
void EmbreeScene::add_grids(const Heightfield& terrain) {
  const int w = terrain.width, h = terrain.height;
  constexpr int kCellsPerGrid = kMaxGridVertices - 1;
  const int grids_x = (w - 2) / kCellsPerGrid + 1, grids_y = (h - 2) / kCellsPerGrid + 1;
  RTCGeometry geom = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_GRID);
  auto* xyz = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), std::size_t(w) * h));
  auto* grids = static_cast<RTCGrid*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_GRID, 0, RTC_FORMAT_GRID,
                                                              sizeof(RTCGrid), std::size_t(grids_x) * grids_y));
  if (!xyz || !grids) {
    rtcReleaseGeometry(geom);
    throw_on_device_error("allocating the grid buffers");
    throw RunError("Embree: cannot allocate the grid buffers");
  }
  fill_vertices(terrain, xyz);
  for (int gy = 0; gy < grids_y; ++gy) {
    for (int gx = 0; gx < grids_x; ++gx) {
      const int i0 = gx * kCellsPerGrid, j0 = gy * kCellsPerGrid;
      RTCGrid& g = grids[std::size_t(gy) * grids_x + gx];
      g.startVertexID = unsigned(j0 * w + i0);
      g.stride = unsigned(w);
      g.width = static_cast<unsigned short>(std::min(kMaxGridVertices, w - i0));
      g.height = static_cast<unsigned short>(std::min(kMaxGridVertices, h - j0));
    }
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene_.get(), geom);
  rtcReleaseGeometry(geom);
  stats_.primitives = std::uint64_t(w - 1) * (h - 1);
}

}  // namespace skyrender
