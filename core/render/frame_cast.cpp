// FrameRenderer's first pass, the ray cast (frame_renderer.h): primary rays in coherent 4x4
// packets, the ground sphere, occlusion rays. Kept apart from the shading pass so that each can be
// read (and optimised) on its own; both fill or read the same per-pixel buffers.
#include "core/common/stopwatch.h"
#include "core/render/frame_renderer.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include <glm/geometric.hpp>

#include "core/common/earth.h"

namespace skyrender {
namespace {

// The cast's tiles (the shading pass has its own): 64x8 pixels, 16 x 2 blocks. Against 16x16
// tiles the pass was ~3 % faster (17.9 against 18.5 ms, interleaved runs): a tile's stores touch
// 8 rows of the frame buffers instead of 16, each row in longer runs. Tile edges fall on
// multiples of 4, so the blocks, and so the bits, do not depend on the tile shape.
constexpr int kTileWidth = 64, kTileHeight = 8;
// 4x4 rays per TerrainTracer packet, lane nx * row + column for a block nx pixels wide: the used
// lanes come first, as they did in the RayBatch this packet replaced (4 * row + column for every
// full block, and the same lanes as before in the partial blocks at the frame's edges).
constexpr int kPacket = 4;
constexpr float kInf = std::numeric_limits<float>::infinity();

// A prefetch the optimiser keeps: GCC finds a function made only of __builtin_prefetch calls
// free of side effects and deletes its calls (that happened here, silently).
inline void prefetch(const void* p) {
#if defined(__x86_64__) || defined(__i386__)
  asm volatile("prefetcht0 %0" : : "m"(*static_cast<const char*>(p)));
#else
  __builtin_prefetch(p, 1);
#endif
}

}  // namespace

// What one lane of a traced packet met: the terrain (Embree's hit), else the ground sphere
// (exactly, in double: the terrain patch ends, the Earth does not), else the sky. The ground
// sphere is tried only for rays below the observer's geometric horizon; the margin on
// mu_ground_max covers the float rounding of mu (a ray just above it is tested exactly, in double,
// and missed). The reference for the 4-lane path below, and the path of partial rows.
void FrameRenderer::resolve_lane(const RayHitPacket& packet, int lane, const CastObserver& obs, HitKind& kind, float& t_out_m,
                                 double& t_m) {
  const float dx = packet.dir_x[lane], dy = packet.dir_y[lane], dz = packet.dir_z[lane];
  double t = std::numeric_limits<double>::infinity();
  kind = HitKind::kSky;
  if (packet.hit(lane)) t = packet.tfar[lane], kind = HitKind::kTerrain;
  if (dx * obs.up_f.x + dy * obs.up_f.y + dz * obs.up_f.z < obs.mu_ground_max) {
    const double t_ground = earth::distance_to_ground_m(obs.r_m, glm::dot(glm::dvec3(dx, dy, dz), obs.up));
    if (t_ground >= 0.0 && t_ground < t) t = t_ground, kind = HitKind::kGround;
  }
  t_m = t;
  t_out_m = kind == HitKind::kSky ? 0.0f : static_cast<float>(t);
}

#if defined(__SSE2__)
// resolve_lane for the four lanes of row `row` at once, stored straight into the frame buffers
// (t_m, kind, lit: the row's first pixel): the same operations in the same order, in float where
// resolve_lane is in float and in double where it is in double (SSE2 rounds each like the scalar
// unit, and there is no FMA in the baseline x86-64 build), so the bits are resolve_lane's
// (tested). The branches of the scalar loop (terrain or not, below the horizon or not, ground
// nearer or not) were mispredicted along every silhouette; here they are masks, and the
// double-precision ground sphere runs only for rows with a lane that may meet it. t_ground_m
// gets the lanes' double distances to the ground (for the occlusion rays) when that ran.
void FrameRenderer::resolve_row_of_4(const RayHitPacket& packet, int row, const CastObserver& obs, float* t_m, HitKind* kind_out,
                                     std::uint8_t* lit_out, double* t_ground_m) {
  const int i = 4 * row;
  const __m128 dx = _mm_load_ps(packet.dir_x + i), dy = _mm_load_ps(packet.dir_y + i), dz = _mm_load_ps(packet.dir_z + i);
  const __m128 mu_f = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, _mm_set1_ps(obs.up_f.x)), _mm_mul_ps(dy, _mm_set1_ps(obs.up_f.y))),
                                 _mm_mul_ps(dz, _mm_set1_ps(obs.up_f.z)));
  const __m128 below = _mm_cmplt_ps(mu_f, _mm_set1_ps(obs.mu_ground_max));
  const __m128i no_hit = _mm_cmpeq_epi32(_mm_load_si128(reinterpret_cast<const __m128i*>(packet.geom_id + i)),
                                         _mm_set1_epi32(static_cast<int>(RayHitPacket::kNoHit)));
  const __m128 hit = _mm_castsi128_ps(_mm_xor_si128(no_hit, _mm_set1_epi32(-1)));
  const __m128 tfar = _mm_load_ps(packet.tfar + i);
  // kind: 1 (terrain) where hit, then 2 (ground) where the ground is nearer; t: tfar or 0.
  __m128i kind = _mm_and_si128(_mm_castps_si128(hit), _mm_set1_epi32(1));
  __m128 t_out = _mm_and_ps(hit, tfar);
  // A terrain hit nearer than the ground sphere can ever be needs no root: the sphere lies below
  // the plane tangent to it under the observer, which a ray of cosine mu < 0 reaches at
  // h / -mu, so t_ground >= h / -mu. The test is in float with slack both ways (obs): mu_f is
  // within kMuSlack of the double mu, and the bound has 0.1 % + 1 mm to spare, so a lane it
  // drops is one whose double test would have kept the terrain. Most rows below the horizon
  // are terrain close enough for it (the demo's foreground).
  const __m128 terrain_nearer = _mm_and_ps(
      hit, _mm_cmplt_ps(_mm_mul_ps(tfar, _mm_sub_ps(_mm_set1_ps(CastObserver::kMuSlack), mu_f)), _mm_set1_ps(obs.ground_bound_m)));
  const __m128 candidates = _mm_andnot_ps(terrain_nearer, below);
  if (_mm_movemask_ps(candidates) != 0) {
    const __m128 t_terrain = _mm_or_ps(t_out, _mm_andnot_ps(hit, _mm_set1_ps(kInf)));  // +inf where no hit
    __m128d ground_half[2];
    __m128 t_ground_f[2];
    for (int h = 0; h < 2; ++h) {
      // Lanes 2h, 2h + 1 in double: distance_to_ground_m(r, dot(dvec3(d), up)).
      const auto lo = [h](__m128 v) { return _mm_cvtps_pd(h == 0 ? v : _mm_movehl_ps(v, v)); };
      const __m128d mu = _mm_add_pd(_mm_add_pd(_mm_mul_pd(lo(dx), _mm_set1_pd(obs.up.x)), _mm_mul_pd(lo(dy), _mm_set1_pd(obs.up.y))),
                                    _mm_mul_pd(lo(dz), _mm_set1_pd(obs.up.z)));
      const double R = earth::kGroundRadius_m;
      const __m128d disc = _mm_add_pd(_mm_mul_pd(_mm_set1_pd(obs.r_m * obs.r_m), _mm_sub_pd(_mm_mul_pd(mu, mu), _mm_set1_pd(1.0))),
                                      _mm_set1_pd(R * R));
      // The ray meets the sphere when mu < 0 and disc >= 0 (distance_to_ground_m's test, negated;
      // neither is NaN); then t = max(0, -r mu - sqrt(disc)), else -1.
      const __m128d meets = _mm_and_pd(_mm_cmplt_pd(mu, _mm_setzero_pd()), _mm_cmpge_pd(disc, _mm_setzero_pd()));
      const __m128d root = _mm_sub_pd(_mm_mul_pd(_mm_set1_pd(-obs.r_m), mu), _mm_sqrt_pd(_mm_max_pd(disc, _mm_setzero_pd())));
      const __m128d t_ground = _mm_or_pd(_mm_and_pd(meets, _mm_max_pd(root, _mm_setzero_pd())), _mm_andnot_pd(meets, _mm_set1_pd(-1.0)));
      _mm_storeu_pd(t_ground_m + i + 2 * h, t_ground);
      // t_ground >= 0 && t_ground < t, against the terrain distance in double.
      ground_half[h] = _mm_and_pd(_mm_cmpge_pd(t_ground, _mm_setzero_pd()), _mm_cmplt_pd(t_ground, lo(t_terrain)));
      t_ground_f[h] = _mm_cvtpd_ps(t_ground);
    }
    // The two 64-bit masks to four 32-bit ones (each half of a 64-bit mask is all ones or zeros).
    const __m128 ground = _mm_and_ps(
        candidates, _mm_shuffle_ps(_mm_castpd_ps(ground_half[0]), _mm_castpd_ps(ground_half[1]), _MM_SHUFFLE(2, 0, 2, 0)));
    const __m128 t_ground4 = _mm_movelh_ps(t_ground_f[0], t_ground_f[1]);
    kind = _mm_or_si128(_mm_andnot_si128(_mm_castps_si128(ground), kind), _mm_and_si128(_mm_castps_si128(ground), _mm_set1_epi32(2)));
    t_out = _mm_or_ps(_mm_andnot_ps(ground, t_out), _mm_and_ps(ground, t_ground4));
  }
  _mm_storeu_ps(t_m, t_out);
  const __m128i kind16 = _mm_packs_epi32(kind, kind);
  const std::uint32_t kind4 = static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_packus_epi16(kind16, kind16)));
  static_assert(sizeof(HitKind) == 1 && static_cast<int>(HitKind::kTerrain) == 1 && static_cast<int>(HitKind::kGround) == 2);
  std::memcpy(kind_out, &kind4, 4);
  const std::uint32_t lit4 = 0x01010101u;  // sun visible until an occlusion ray says otherwise
  std::memcpy(lit_out, &lit4, 4);
}
#endif

// The tile's lines of t_, kind_ and lit_, asked for before its packets are traced. The frame
// buffers (5.5 MB at 1280x720) do not stay in the 2 MB L2 from one frame to the next, and the
// pass writes them 4 pixels at a time, rows 5 kB apart: those stores cost ~4 ms of the pass
// (measured: the same pass storing into a 4-pixel scratch buffer was 4 ms faster); with this
// prefetch, ~1 ms (64x8 tiles: 17.9 against 18.8 ms without). Prefetching each 4-row band as it
// starts, or the next band, and prefetchw instead of prefetcht0, were no better.
void FrameRenderer::prefetch_tile_buffers(int x0, int y0, int x1, int y1) const {
  constexpr std::size_t kLine = 64;
  const auto lines = [](const void* first, const void* last) {
    const char* p = static_cast<const char*>(first);
    for (; p < static_cast<const char*>(last); p += kLine) prefetch(p);
    prefetch(last);
  };
  for (int y = y0; y < y1; ++y) {
    const std::size_t first = static_cast<std::size_t>(y) * width_ + x0, last = first + (x1 - x0) - 1;
    lines(&t_[first], &t_[last]);
    lines(&kind_[first], &kind_[last]);
    lines(&lit_[first], &lit_[last]);
  }
}

void FrameRenderer::cast_tile(const PixelDirections& directions, const glm::dvec3& origin, int x0, int y0, int x1, int y1,
                              const glm::dvec3& sun_world, std::uint64_t& shadow_rays) {
  CastObserver obs;
  obs.r_m = glm::length(origin - earth::centre());
  obs.up = (origin - earth::centre()) / obs.r_m;
  obs.up_f = glm::vec3(obs.up);
  obs.mu_ground_max = static_cast<float>(earth::mu_horizon(obs.r_m)) + 1e-5f;
  obs.ground_bound_m = static_cast<float>(0.999 * (obs.r_m - earth::kGroundRadius_m) - 1e-3);
  const float ox = static_cast<float>(origin.x), oy = static_cast<float>(origin.y), oz = static_cast<float>(origin.z);
  const bool trace_shadows = shadows_ && tracer_;
  // One packet for the tile: the origins and tnear do not change from one block to the next, and
  // Embree writes only tfar and the hit.
  RayHitPacket packet;
  for (int i = 0; i < RayHitPacket::kSize; ++i) {
    packet.org_x[i] = ox, packet.org_y[i] = oy, packet.org_z[i] = oz;
    packet.tnear[i] = 0.0f;
    packet.dir_x[i] = 0.0f, packet.dir_y[i] = 0.0f, packet.dir_z[i] = 1.0f;  // unused lanes of partial blocks
  }
  prefetch_tile_buffers(x0, y0, x1, y1);
  for (int by = y0; by < y1; by += kPacket) {
    for (int bx = x0; bx < x1; bx += kPacket) {
      const int nx = std::min(kPacket, x1 - bx), ny = std::min(kPacket, y1 - by);
      const std::uint32_t lanes = (1u << (nx * ny)) - 1u;
      for (int r = 0; r < ny; ++r) {
        const int i0 = nx * r;
        if (nx == kPacket) {
          directions.row_of_4(bx, by + r, packet.dir_x + i0, packet.dir_y + i0, packet.dir_z + i0);
        } else {
          for (int k = 0; k < nx; ++k) {
            const glm::vec3 d = directions(bx + k, by + r);
            packet.dir_x[i0 + k] = d.x, packet.dir_y[i0 + k] = d.y, packet.dir_z[i0 + k] = d.z;
          }
        }
      }
      for (int i = 0; i < RayHitPacket::kSize; ++i) packet.tfar[i] = kInf;
      if (tracer_) {
        tracer_->intersect_packet(packet, lanes);
      } else {
        for (int i = 0; i < RayHitPacket::kSize; ++i) packet.geom_id[i] = RayHitPacket::kNoHit;
      }
      double t_ground_m[RayHitPacket::kSize];  // set where the ground sphere was computed
      for (int r = 0; r < ny; ++r) {
        const std::size_t p0 = static_cast<std::size_t>(by + r) * width_ + bx;
#if defined(__SSE2__)
        if (nx == kPacket) {
          resolve_row_of_4(packet, r, obs, &t_[p0], &kind_[p0], &lit_[p0], t_ground_m);
          continue;
        }
#endif
        for (int k = 0; k < nx; ++k) {
          const int i = nx * r + k;
          HitKind kind;
          float t_out;
          double t;
          resolve_lane(packet, i, obs, kind, t_out, t);
          kind_[p0 + k] = kind;
          t_[p0 + k] = t_out;
          lit_[p0 + k] = 1;
          if (kind == HitKind::kGround) t_ground_m[i] = t;
        }
      }
      if (!trace_shadows) continue;
      // Occlusion rays toward the sun for the lanes that met something.
      RayBatch shadow;
      shadow.count = 0;
      int shadow_pixel[RayBatch::kSize];
      for (int r = 0; r < ny; ++r) {
        for (int k = 0; k < nx; ++k) {
          const int i = nx * r + k;
          const std::size_t p = static_cast<std::size_t>(by + r) * width_ + bx + k;
          if (kind_[p] == HitKind::kSky) continue;
          // The distance in double: Embree's float for the terrain, the double root for the ground.
          const double t = kind_[p] == HitKind::kTerrain ? static_cast<double>(packet.tfar[i]) : t_ground_m[i];
          const glm::dvec3 dir(packet.dir_x[i], packet.dir_y[i], packet.dir_z[i]);
          const glm::dvec3 hit = origin + t * dir;
          const glm::dvec3 up = earth::up(hit);
          if (glm::dot(up, sun_world) <= -0.2) { lit_[p] = 0; continue; }  // far below the horizon: no sun anyway
          // The occlusion ray starts half a metre above the surface to clear its own triangle
          // (float positions are good to about a centimetre within the 200 km patch).
          const glm::dvec3 o = hit + 0.5 * up;
          const int s = shadow.count++;
          shadow_pixel[s] = static_cast<int>(p);
          shadow.org_x[s] = static_cast<float>(o.x), shadow.org_y[s] = static_cast<float>(o.y), shadow.org_z[s] = static_cast<float>(o.z);
          shadow.dir_x[s] = static_cast<float>(sun_world.x), shadow.dir_y[s] = static_cast<float>(sun_world.y);
          shadow.dir_z[s] = static_cast<float>(sun_world.z);
          shadow.tnear[s] = 0.5f;
          shadow.tfar[s] = std::numeric_limits<float>::infinity();
        }
      }
      if (shadow.count > 0) {
        bool occluded[RayBatch::kSize];
        tracer_->occluded(shadow, occluded);
        for (int s = 0; s < shadow.count; ++s) lit_[static_cast<std::size_t>(shadow_pixel[s])] = occluded[s] ? 0 : 1;
        shadow_rays += static_cast<std::uint64_t>(shadow.count);
      }
    }
  }
}

FrameTimes FrameRenderer::cast(const FrameSetup& setup) {
  FrameTimes times;
  const PixelDirections directions(PinholeCamera(setup.pose, setup.vertical_fov_deg, width_, height_));
  const int tiles_x = (width_ + kTileWidth - 1) / kTileWidth, tiles_y = (height_ + kTileHeight - 1) / kTileHeight;
  const Stopwatch t0;
  std::atomic<std::uint64_t> shadow_rays{0};
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tiles_y, 1, 0, tiles_x, 1), [&](const tbb::blocked_range2d<int>& r) {
    std::uint64_t local = 0;
    for (int ty = r.rows().begin(); ty < r.rows().end(); ++ty)
      for (int tx = r.cols().begin(); tx < r.cols().end(); ++tx)
        cast_tile(directions, setup.pose.position_world, tx * kTileWidth, ty * kTileHeight, std::min((tx + 1) * kTileWidth, width_),
                  std::min((ty + 1) * kTileHeight, height_), setup.sun_world, local);
    shadow_rays += local;
  });
  times.raycast_ms = t0.elapsed_ms();
  times.primary_rays = static_cast<std::uint64_t>(width_) * height_;
  times.shadow_rays = shadow_rays.load();
  return times;
}

}  // namespace skyrender
