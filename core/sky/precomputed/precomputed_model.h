#pragma once
// PrecomputedModel: the `precomputed` AtmosphereModel (docs/spec/cli.md, "Models";
// docs/precomputed-model.md): the reference solver's rays tabulated once per atmosphere
// (precomputed_tables.h, Bruneton 2017's parametrisation) and read per pixel:
//   sky radiance  L(x, v)   = rest(x, v) + P_M(nu) M(x, v) [+ ground(x, v) below the horizon]
//   aerial perspective of the segment x -> y = x + d v:
//     T(x, y) from the additive optical columns, N(x, y) = N_top(x) - N_top(y) (rays to the top;
//       the reversed rays' for the ground), exp(-tau) collapsed to Rgb as the reference does
//     S(x, y) = S(x) - T(x, y) S(y),   S = rest + P_M(nu) M   (Bruneton's difference, both ends
//       read in the half of x's ray: to the ground or to the top), per part (rest, M) on the nodes
//       of a per-frame in-scatter volume over (mu, azimuth, d) and read trilinearly, P_M at the
//       pixel's own nu
//   Bruneton & Neyret 2008's blend of the rays mu_h -+ eps for near-horizontal segments is only in
//   the direct 4D path (segment_direct, horizon_band, off by default; docs/precomputed-model.md).
// prepare() derives the frame's small tables from them (frame_tables.h: a 2D sky slice and a 2D
// transmittance table over (mu, d), 1-2.5 ms; the in-scatter volume's blocks as pixels read them);
// the 4D tables are built once, at the first prepare()
// (from the reference solver of the atmosphere, itself loaded from or stored into the disk cache),
// or read from the disk cache.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/atmosphere/atmosphere.h"
#include "core/sky/atmosphere_model.h"
#include "core/sky/precomputed/frame_tables.h"
#include "core/sky/precomputed/pixel_lanes.h"
#include "core/sky/precomputed/precomputed_tables.h"
#include "core/sky/precomputed/table_lookup.h"

namespace skyrender {

// Version of what the tables hold and how they are read (part of the cache key and identity).
inline constexpr int kPrecomputedTablesVersion = 4;  // 3: sun axis piecewise linear in angle; 4: segments from the in-scatter volume

struct PrecomputedModelSettings {
  std::filesystem::path cache_dir;  // tables (the reference's and these); empty = no disk cache
  PrecomputedSizes sizes{};
  double reference_resolution_scale = 1.0;  // of the reference solver's own tables (coarser in tests)
  // Half-width (in mu) of the band around the geometric horizon where a segment is the blend of
  // the rays mu_h - eps and mu_h + eps (Bruneton & Neyret 2008; docs/precomputed-model.md); read by
  // segment_direct only, not by the per-pixel path.
  double horizon_band = 0.0;
  FrameTableSizes frame{};
};

class PrecomputedModel : public AtmosphereModel {
 public:
  static constexpr double kMaxAltitude_m = 60e3;
  static constexpr double kMaxSunZenith_deg = 100.0;

  PrecomputedModel(const AtmosphereParameters& parameters, const PrecomputedModelSettings& settings);

  std::string_view name() const override { return "precomputed"; }
  std::string valid_range() const override;
  std::string identity() const override;
  std::optional<std::string> refuse(const SkyConditions& c) const override;
  bool prepare(const SkyConditions& conditions) override;

  Rgb sky_radiance(const glm::dvec3& view_sun_frame) const override;
  SegmentLight segment(const glm::dvec3& view_sun_frame, double length_m) const override;
  void sky_radiance_batch(const ViewBatch& views, RgbBatch& radiance) const override;
  void segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const override;

  // The key of the tables (inputs spelt out) and whether the last build read them from the cache.
  std::string table_key() const;
  bool loaded_from_cache() const { return from_cache_; }
  double build_seconds() const { return build_s_; }
  const PrecomputedTables& tables() const { return *tables_; }
  // The direct answers from the 4D tables (what the frame tables interpolate; tests).
  Rgb sky_radiance_direct(const glm::dvec3& view_sun_frame) const;
  SegmentLight segment_direct(const glm::dvec3& view_sun_frame, double length_m) const;
  double last_prepare_ms() const { return prepare_ms_; }
  // The in-scatter volume's blocks (frame_tables.h): how many the frame has computed so far, of
  // how many, and all of them at once (tests, benchmarks: the cost of a whole volume).
  std::size_t inscatter_blocks_ready() const { return frame_.inscatter_ready.ready_count(); }
  std::size_t inscatter_blocks() const { return frame_.inscatter_ready.size(); }
  void fill_inscatter_volume() const;
  // What the per-pixel path reads for the prepared frame (pixel_lanes.h; the lane-width test).
  const PixelFrame& pixel_frame() const { return pixel_; }

 private:
  Atmosphere atm_;
  PrecomputedModelSettings settings_;
  std::unique_ptr<PrecomputedTables> tables_;
  std::unique_ptr<TableReader<6>> air_;
  std::unique_ptr<TableReader<3>> ground_;
  FrameTables frame_;
  PixelFrame pixel_{};  // what the per-pixel path reads (pixel_lanes.h), pointing into frame_ and tables_
  double prepare_ms_ = 0.0;
  std::optional<SkyConditions> last_;
  double r_m_ = 0.0, mu_s_ = 1.0, sin_s_ = 0.0;
  bool from_cache_ = false;
  double build_s_ = 0.0;

  void load_or_build();
  void build_frame_tables();
  void build_pixel_frame();
  // rest and M of the ray (r, mu) without the ground: six floats.
  void air(double r, double mu, double mu_s, double nu, bool meets_ground, float out[6]) const;
  // The segment for one direction (unit, sun frame) and length, and its two parts.
  void segment_of(double mu, double nu, double length_m, float transmittance[3], float inscatter[3]) const;
  void transmittance_of(double mu, double d, bool meets_ground, float transmittance[3]) const;
  // rest and M parts of S(x, y) for the segment's transmittance.
  void inscatter_along(double mu, double nu, double d, bool meets_ground, const float transmittance[3], float parts[6]) const;
  void sky_of(double mu, double nu, float out[3]) const;
};

std::unique_ptr<AtmosphereModel> make_precomputed_model(const AtmosphereParameters& parameters,
                                                        const PrecomputedModelSettings& settings);

}  // namespace skyrender
