#include "core/bake/synthetic_sky_model.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/common/fnv1a.h"
#include "core/sky/perez_lut/sky_directions.h"

namespace skyrender {

SyntheticSkyTruth synthetic_sky_truth(double turbidity, const SkyConditions& c) {
  const double T = 2.0 + (std::clamp(turbidity, 1.0, 12.0) - 1.5) * 8.0 / 8.5;
  const double h_km = std::clamp(c.observer_altitude_m, 0.0, 40e3) / 1000.0;
  const double ts = std::clamp(c.sun_zenith_rad, 0.0, 96.0 * kPi / 180.0);
  const double thin = 1.0 - std::exp(-h_km / 8.0);  // 0 at the ground, -> 1 high up
  SyntheticSkyTruth t;
  t.perez[0] = {0.1787 * T - 1.4630 + 0.3 * thin, -0.3554 * T + 0.4275 - 0.2 * thin, -0.0227 * T + 5.3251,
                0.1206 * T - 2.5771 - 0.5 * thin, -0.0670 * T + 0.3703};
  t.perez[1] = {-0.0193 * T - 0.2592, -0.0665 * T + 0.0008, -0.0004 * T + 0.2125, -0.0641 * T - 0.8989,
                -0.0033 * T + 0.0452};
  t.perez[2] = {-0.0167 * T - 0.2608, -0.0950 * T + 0.0092, -0.0079 * T + 0.2102, -0.0441 * T - 1.6537,
                -0.0109 * T + 0.0529};
  // Preetham's zenith luminance (kcd m^-2 -> cd m^-2), dimmed with altitude and faded smoothly to a
  // twilight value past the horizon.
  const double chi = (4.0 / 9.0 - T / 120.0) * (kPi - 2.0 * std::min(ts, 0.5 * kPi));
  const double Yz_kcd = (4.0453 * T - 4.9710) * std::tan(chi) - 0.2155 * T + 2.4192;
  const double past = std::max(0.0, ts - 0.5 * kPi);
  t.zenith.Y = 1000.0 * std::max(0.05, Yz_kcd) * (1.0 - 0.6 * thin) * std::exp(-20.0 * past);
  const double s2 = (ts / (0.5 * kPi)) * (ts / (0.5 * kPi));
  t.zenith.x = 0.25 + 0.004 * T + 0.04 * s2 - 0.02 * thin;
  t.zenith.y = 0.26 + 0.003 * T + 0.03 * s2 - 0.02 * thin;
  return t;
}

namespace {

class SyntheticSkyModel final : public AtmosphereModel {
 public:
  SyntheticSkyModel(double turbidity, double noise) : turbidity_(turbidity), noise_(noise) {}
  std::string_view name() const override { return "synthetic-perez"; }
  std::string valid_range() const override { return "any (a test sky)"; }
  bool prepare(const SkyConditions& c) override {
    if (prepared_ && c == conditions_) return false;
    conditions_ = c;
    truth_ = synthetic_sky_truth(turbidity_, c);
    dip_ = horizon_dip_rad(c.observer_altitude_m);
    prepared_ = true;
    ++rebuild_count_;
    return true;
  }
  Rgb sky_radiance(const glm::dvec3& v) const override { return to_linear_srgb(to_xyz(sky_yxy(v))); }
  SegmentLight segment(const glm::dvec3&, double) const override { return {}; }

  Yxy sky_yxy(const glm::dvec3& v) const {
    const double zenith = std::acos(std::clamp(v.z, -1.0, 1.0));
    const double c = gradation_cosine(HorizonMapping::kRemappedZenith, zenith, dip_);
    const double gamma = angle_to_sun_rad(v, conditions_.sun_zenith_rad);
    const double ts = conditions_.sun_zenith_rad;
    Yxy out{perez_value(truth_.perez[0], truth_.zenith.Y, c, gamma, 1.0, ts),
            perez_value(truth_.perez[1], truth_.zenith.x, c, gamma, 1.0, ts),
            perez_value(truth_.perez[2], truth_.zenith.y, c, gamma, 1.0, ts)};
    if (noise_ > 0.0) {
      Fnv1a64 h;
      h.f64(v.x).f64(v.y).f64(v.z).f64(conditions_.observer_altitude_m).f64(ts).f64(turbidity_);
      std::uint64_t s = h.value();
      auto uniform = [&s] {  // splitmix64 -> [-1, 1)
        s += 0x9e3779b97f4a7c15ULL;
        std::uint64_t z = s;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        z ^= z >> 31;
        return static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
      };
      out.Y *= 1.0 + noise_ * uniform();
      out.x *= 1.0 + noise_ * uniform();
      out.y *= 1.0 + noise_ * uniform();
    }
    return out;
  }

 private:
  double turbidity_;
  double noise_;
  bool prepared_ = false;
  SkyConditions conditions_;
  SyntheticSkyTruth truth_;
  double dip_ = 0.0;
};

}  // namespace

std::unique_ptr<AtmosphereModel> make_synthetic_sky_model(double turbidity, double noise) {
  return std::make_unique<SyntheticSkyModel>(turbidity, noise);
}

}  // namespace skyrender
