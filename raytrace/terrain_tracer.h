#pragma once
// TerrainTracer: the thin ray-casting layer over Embree. Nothing outside raytrace/ sees an Embree
// type; the renderer hands it batches of up to 16 rays (a 4x4 pixel block, coherent) and gets back
// hit distances; the map coordinates of a hit are Heightfield::map_coordinates(org + t * dir).
#include <cstdint>
#include <memory>
#include <string>

#include "core/terrain/heightfield.h"

namespace skyrender {

// Structure-of-arrays batch of rays in the world frame (metres). Unused lanes: count < 16.
// Origins are relative to the world origin; tmax = +inf for unbounded rays.
struct RayBatch {
  static constexpr int kSize = 16;
  int count = 0;
  float org_x[kSize], org_y[kSize], org_z[kSize];
  float dir_x[kSize], dir_y[kSize], dir_z[kSize];  // unit vectors
  float tnear[kSize], tfar[kSize];
};

// Lanes at or beyond RayBatch::count are always misses (t = +inf, hit = false).
struct HitBatch {
  float t[RayBatch::kSize];     // distance to the hit, +inf on a miss
  bool hit[RayBatch::kSize];
};

// A 16-ray packet the caller fills in place and reads the hits back from: laid out exactly like
// Embree's RTCRayHit16 (static_asserts in terrain_tracer.cpp), so TerrainTracer::intersect_packet
// hands it to Embree without copying a RayBatch in and a HitBatch out. It is for the renderer's
// ray-cast pass, which builds a packet per 4x4 block; RayBatch stays the simple interface.
// The caller sets org, dir (unit), tnear and tfar of the lanes it traces; the constructor sets the
// fields that never change (time, mask, id, flags), and Embree leaves them alone. After the call
// a lane hit the terrain iff hit(i); then tfar[i] is the distance, otherwise tfar[i] is unchanged.
struct alignas(64) RayHitPacket {
  static constexpr int kSize = RayBatch::kSize;
  static constexpr unsigned kNoHit = ~0u;  // geom_id of a lane that met nothing

  RayHitPacket() {
    for (int i = 0; i < kSize; ++i) {
      time[i] = 0.0f, mask[i] = ~0u, id[i] = static_cast<unsigned>(i), flags[i] = 0;
      geom_id[i] = kNoHit, inst_id[i] = kNoHit;
    }
  }
  bool hit(int i) const { return geom_id[i] != kNoHit; }

  // The ray (Embree's RTCRay16).
  float org_x[kSize], org_y[kSize], org_z[kSize], tnear[kSize];
  float dir_x[kSize], dir_y[kSize], dir_z[kSize], time[kSize];
  float tfar[kSize];
  unsigned mask[kSize], id[kSize], flags[kSize];
  // The hit (Embree's RTCHit16 with one instance level); set by intersect_packet.
  float ng_x[kSize], ng_y[kSize], ng_z[kSize], u[kSize], v[kSize];
  unsigned prim_id[kSize], geom_id[kSize], inst_id[kSize];
};

enum class TerrainGeometryKind { kTriangles, kGrid };

struct TerrainTracerStats {
  std::uint64_t primitives = 0;  // triangles, or grid quads
  double build_ms = 0.0;           // rtcCommitScene (the BVH build) alone
  double setup_ms = 0.0;           // device, vertex and index buffers, before the build
  std::uint64_t memory_bytes = 0;  // Embree's scene memory plus our vertex/index buffers
  std::uint64_t peak_memory_bytes = 0;  // the most Embree held at once during set-up and build
  TerrainGeometryKind kind = TerrainGeometryKind::kTriangles;
};

class TerrainTracer {
 public:
  virtual ~TerrainTracer() = default;

  // Builds the Embree device and scene once (per sequence). Uses the process's TBB arena for
  // threads (never a "threads=N" device string; see docs/spec/dependencies.md pitfall 5).
  // Throws InputError for a heightfield that makes no scene (under 2x2 samples, height array of
  // the wrong size), RunError when Embree fails. docs/raytrace.md compares the two kinds.
  static std::unique_ptr<TerrainTracer> create(const Heightfield& terrain,
                                               TerrainGeometryKind kind = TerrainGeometryKind::kTriangles);

  // Closest hits of a coherent batch (primary rays). Thread-safe. A count outside [0, 16] is a
  // programming error: std::invalid_argument (here and in occluded).
  virtual void intersect(const RayBatch& rays, HitBatch& hits) const = 0;
  // Closest hits of the lanes of a packet whose bit is set in `lanes` (bit i: lane i), in place:
  // the same rays give the same hits, bit for bit, as intersect. Lanes not traced come back as
  // misses (their tfar untouched). Thread-safe.
  virtual void intersect_packet(RayHitPacket& packet, std::uint32_t lanes) const = 0;
  // Occlusion of a batch (shadow rays): occluded[i] true when something lies in [tnear, tfar].
  // Writes RayBatch::kSize flags; lanes at or beyond count are false.
  virtual void occluded(const RayBatch& rays, bool* occluded) const = 0;

  virtual TerrainTracerStats stats() const = 0;
};

}  // namespace skyrender
