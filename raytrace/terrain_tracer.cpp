// TerrainTracer over an EmbreeScene: 16-ray coherent packets (terrain_tracer.h).
#include "raytrace/terrain_tracer.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "core/common/earth.h"
#include "raytrace/embree_scene.h"

namespace skyrender {
namespace {

constexpr int kLanes = RayBatch::kSize;
static_assert(kLanes == 16, "the batch maps onto Embree's 16-wide packets");
constexpr float kInf = std::numeric_limits<float>::infinity();

// RayHitPacket is handed to Embree as an RTCRayHit16: the same bytes in the same places.
static_assert(RTC_MAX_INSTANCE_LEVEL_COUNT == 1, "RayHitPacket holds one instance level");
static_assert(sizeof(RayHitPacket) == sizeof(RTCRayHit16) && alignof(RayHitPacket) >= 64);
static_assert(offsetof(RayHitPacket, org_x) == offsetof(RTCRayHit16, ray.org_x));
static_assert(offsetof(RayHitPacket, org_y) == offsetof(RTCRayHit16, ray.org_y));
static_assert(offsetof(RayHitPacket, org_z) == offsetof(RTCRayHit16, ray.org_z));
static_assert(offsetof(RayHitPacket, tnear) == offsetof(RTCRayHit16, ray.tnear));
static_assert(offsetof(RayHitPacket, dir_x) == offsetof(RTCRayHit16, ray.dir_x));
static_assert(offsetof(RayHitPacket, dir_y) == offsetof(RTCRayHit16, ray.dir_y));
static_assert(offsetof(RayHitPacket, dir_z) == offsetof(RTCRayHit16, ray.dir_z));
static_assert(offsetof(RayHitPacket, time) == offsetof(RTCRayHit16, ray.time));
static_assert(offsetof(RayHitPacket, tfar) == offsetof(RTCRayHit16, ray.tfar));
static_assert(offsetof(RayHitPacket, mask) == offsetof(RTCRayHit16, ray.mask));
static_assert(offsetof(RayHitPacket, id) == offsetof(RTCRayHit16, ray.id));
static_assert(offsetof(RayHitPacket, flags) == offsetof(RTCRayHit16, ray.flags));
static_assert(offsetof(RayHitPacket, ng_x) == offsetof(RTCRayHit16, hit.Ng_x));
static_assert(offsetof(RayHitPacket, ng_y) == offsetof(RTCRayHit16, hit.Ng_y));
static_assert(offsetof(RayHitPacket, ng_z) == offsetof(RTCRayHit16, hit.Ng_z));
static_assert(offsetof(RayHitPacket, u) == offsetof(RTCRayHit16, hit.u));
static_assert(offsetof(RayHitPacket, v) == offsetof(RTCRayHit16, hit.v));
static_assert(offsetof(RayHitPacket, prim_id) == offsetof(RTCRayHit16, hit.primID));
static_assert(offsetof(RayHitPacket, geom_id) == offsetof(RTCRayHit16, hit.geomID));
static_assert(offsetof(RayHitPacket, inst_id) == offsetof(RTCRayHit16, hit.instID));
static_assert(RayHitPacket::kNoHit == RTC_INVALID_GEOMETRY_ID);

// Embree's valid mask: -1 for the lanes to trace, 0 for the others.
struct alignas(64) ValidMask {
  int lane[kLanes];
};

int lane_count(const RayBatch& rays) {
  if (rays.count < 0 || rays.count > kLanes)
    throw std::invalid_argument("RayBatch::count must be in [0, 16], got " + std::to_string(rays.count));
  return rays.count;
}

ValidMask valid_mask(int count) {
  ValidMask m;
  for (int i = 0; i < kLanes; ++i) m.lane[i] = i < count ? -1 : 0;
  return m;
}

constexpr ValidMask kAllLanes = {{-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1}};

ValidMask valid_mask_of_bits(std::uint32_t lanes) {
  ValidMask m;
  for (int i = 0; i < kLanes; ++i) m.lane[i] = (lanes >> i) & 1u ? -1 : 0;
  return m;
}

// Copies the used lanes of a batch into an Embree ray packet. The unused lanes get a harmless
// ray (they are masked off, but are never left uninitialised).
void fill_packet(const RayBatch& rays, int count, RTCRay16& r) {
  if (count == kLanes) {
    std::memcpy(r.org_x, rays.org_x, sizeof r.org_x);
    std::memcpy(r.org_y, rays.org_y, sizeof r.org_y);
    std::memcpy(r.org_z, rays.org_z, sizeof r.org_z);
    std::memcpy(r.dir_x, rays.dir_x, sizeof r.dir_x);
    std::memcpy(r.dir_y, rays.dir_y, sizeof r.dir_y);
    std::memcpy(r.dir_z, rays.dir_z, sizeof r.dir_z);
    std::memcpy(r.tnear, rays.tnear, sizeof r.tnear);
    std::memcpy(r.tfar, rays.tfar, sizeof r.tfar);
  } else {
    for (int i = 0; i < kLanes; ++i) {
      const bool used = i < count;
      r.org_x[i] = used ? rays.org_x[i] : 0.0f;
      r.org_y[i] = used ? rays.org_y[i] : 0.0f;
      r.org_z[i] = used ? rays.org_z[i] : 0.0f;
      r.dir_x[i] = used ? rays.dir_x[i] : 0.0f;
      r.dir_y[i] = used ? rays.dir_y[i] : 0.0f;
      r.dir_z[i] = used ? rays.dir_z[i] : 1.0f;
      r.tnear[i] = used ? rays.tnear[i] : 0.0f;
      r.tfar[i] = used ? rays.tfar[i] : 0.0f;
    }
  }
  for (int i = 0; i < kLanes; ++i) {
    r.time[i] = 0.0f;
    r.mask[i] = ~0u;
    r.id[i] = unsigned(i);
    r.flags[i] = 0;
  }
}

RTCIntersectContext coherent_context() {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  return context;
}

// The sphere about the Earth's centre that holds all of the terrain: every vertex sits at radius
// R_g + h <= R_g + h_max (heightfield.h), and a ball is convex, so every point of a triangle (or of
// a grid's bilinear patch, a convex combination of its four vertices) lies inside it too. A ray
// that misses this sphere cannot meet the terrain, so a packet whose rays all miss it (the sky
// half of a frame seen from above the mountains) is answered without Embree: exact, not a
// heuristic. The 1 m margin covers the float rounding of the rays.
struct BoundingSphere {
  bool enabled = false;  // off for flat test terrain (no Earth centre)
  glm::dvec3 centre{0.0};
  double radius_m = 0.0;

  static BoundingSphere of(const Heightfield& terrain) {
    BoundingSphere b;
    if (!terrain.follow_curvature || terrain.height_m.empty()) return b;
    b.enabled = true;
    b.centre = earth::centre();
    b.radius_m = earth::kGroundRadius_m + std::max(0.0, static_cast<double>(terrain.max_height_m())) + 1.0;
    return b;
  }
  // Whether the ray o + t d (t >= 0, d of any length) misses the sphere: |oc + t d|^2 = R^2 has no
  // root t >= 0 when the origin is outside and the ray moves away from the centre (b >= 0), or
  // when the quadratic a t^2 + 2 b t + c has no real root (b^2 < a c).
  template <class Rays>  // RayBatch or RayHitPacket
  bool missed_by(const Rays& rays, int i) const {
    const glm::dvec3 oc = glm::dvec3(rays.org_x[i], rays.org_y[i], rays.org_z[i]) - centre;
    const glm::dvec3 d(rays.dir_x[i], rays.dir_y[i], rays.dir_z[i]);
    const double a = glm::dot(d, d), b = glm::dot(oc, d), c = glm::dot(oc, oc) - radius_m * radius_m;
    return c > 0.0 && (b >= 0.0 || b * b < a * c);
  }
  bool missed_by_all(const RayBatch& rays, int count) const {
    if (!enabled) return false;
    for (int i = 0; i < count; ++i)
      if (!missed_by(rays, i)) return false;
    return true;
  }
  bool missed_by_all(const RayHitPacket& packet, std::uint32_t lanes) const {
    if (!enabled) return false;
    for (int i = 0; i < kLanes; ++i)
      if ((lanes >> i) & 1u && !missed_by(packet, i)) return false;
    return true;
  }
};

class EmbreeTerrainTracer final : public TerrainTracer {
 public:
  EmbreeTerrainTracer(const Heightfield& terrain, TerrainGeometryKind kind)
      : scene_(terrain, kind), bounds_(BoundingSphere::of(terrain)) {}

  void intersect(const RayBatch& rays, HitBatch& hits) const override {
    const int count = lane_count(rays);
    if (bounds_.missed_by_all(rays, count)) {
      for (int i = 0; i < kLanes; ++i) hits.hit[i] = false, hits.t[i] = kInf;
      return;
    }
    const ValidMask valid = valid_mask(count);
    alignas(64) RTCRayHit16 packet;
    fill_packet(rays, count, packet.ray);
    for (int i = 0; i < kLanes; ++i) {
      packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context = coherent_context();
    rtcIntersect16(valid.lane, scene_.scene(), &context, &packet);
    for (int i = 0; i < kLanes; ++i) {
      const bool hit = i < count && packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
      hits.hit[i] = hit;
      hits.t[i] = hit ? packet.ray.tfar[i] : kInf;
    }
  }

  void intersect_packet(RayHitPacket& packet, std::uint32_t lanes) const override {
    lanes &= 0xFFFFu;
    for (int i = 0; i < kLanes; ++i) packet.geom_id[i] = RayHitPacket::kNoHit, packet.inst_id[i] = RayHitPacket::kNoHit;
    if (lanes == 0 || bounds_.missed_by_all(packet, lanes)) return;
    ValidMask some;
    const int* valid = kAllLanes.lane;
    if (lanes != 0xFFFFu) some = valid_mask_of_bits(lanes), valid = some.lane;
    RTCIntersectContext context = coherent_context();
    // The same bytes as an RTCRayHit16 (the static_asserts above); Embree, a separate library,
    // reads and writes them only through that type.
    rtcIntersect16(valid, scene_.scene(), &context, reinterpret_cast<RTCRayHit16*>(&packet));
  }

  void occluded(const RayBatch& rays, bool* occluded) const override {
    const int count = lane_count(rays);
    const ValidMask valid = valid_mask(count);
    alignas(64) RTCRay16 packet;
    fill_packet(rays, count, packet);
    RTCIntersectContext context = coherent_context();
    rtcOccluded16(valid.lane, scene_.scene(), &context, &packet);
    // Embree marks an occluded ray by setting its tfar to -inf.
    for (int i = 0; i < kLanes; ++i) occluded[i] = i < count && packet.tfar[i] == -kInf;
  }

  TerrainTracerStats stats() const override { return scene_.stats(); }

 private:
  EmbreeScene scene_;
  BoundingSphere bounds_;
};

}  // namespace

std::unique_ptr<TerrainTracer> TerrainTracer::create(const Heightfield& terrain, TerrainGeometryKind kind) {
  return std::make_unique<EmbreeTerrainTracer>(terrain, kind);
}

}  // namespace skyrender
