// Lighting's per-pixel formula on FloatV lanes (lighting.h), compiled with the models' kernel
// options (AVX2 where the build has it: the top CMakeLists.txt, SKYRENDER_KERNEL_OPTIONS).
#include "core/common/float_lanes.h"
#include "core/common/math_constants.h"
#include "core/shade/lighting.h"

namespace skyrender {

void SunSkyTable::lookup_lanes(const float* altitude_m, const float* mu_s, int n, float* sun_r, float* sun_g, float* sun_b,
                               float* sky_r, float* sky_g, float* sky_b) const {
  const FloatV inv_max(1.0f / static_cast<float>(max_altitude_m_)), zero(0.0f), one(1.0f);
  const FloatV alt_nodes(static_cast<float>(kAltitudes - 1)), mu_nodes(static_cast<float>(kMuS - 1));
  const float min_t_f = static_cast<float>(kMinT);
  const FloatV min_t(min_t_f), inv_t_span(1.0f / (1.0f - min_t_f));
  const FloatV last_i(static_cast<float>(kAltitudes - 2)), last_j(static_cast<float>(kMuS - 2));
  alignas(32) float fi[FloatV::kLanes], fj[FloatV::kLanes], wa[FloatV::kLanes], wm[FloatV::kLanes];
  for (int l = 0; l < n; l += FloatV::kLanes) {
    // Axes as lookup(): u_a = sqrt(clamp(h / h_max)) (N_a - 1); t = sign(mu) sqrt(|mu|), u_m uniform in t.
    const FloatV ua = sqrt(min(max(FloatV::load(altitude_m + l) * inv_max, zero), one)) * alt_nodes;
    const FloatV m = FloatV::load(mu_s + l);
    const FloatV root = sqrt(abs(m));
    const FloatV t = select(m >= zero, root, -root);
    const FloatV um = min(max((t - min_t) * inv_t_span, zero), one) * mu_nodes;
    const FloatV i = min(truncate(ua), last_i), j = min(truncate(um), last_j);
    const FloatV fa = ua - i, fm = um - j;
    if (all((i == FloatV(i.lane(0))) & (j == FloatV(j.lane(0))))) {
      // Every lane in one cell (neighbouring pixels mostly are): its four entries read once and
      // blended on the lanes, in the order of the per-lane blend below (the same bits).
      const Entry* e = &values_[static_cast<std::size_t>(i.lane(0)) * kMuS + static_cast<std::size_t>(j.lane(0))];
      const FloatV w00 = (one - fa) * (one - fm), w01 = (one - fa) * fm, w10 = fa * (one - fm), w11 = fa * fm;
      const Entry &a0 = e[0], &b = e[1], &c = e[kMuS], &d = e[kMuS + 1];
      auto blend = [&](float x00, float x01, float x10, float x11) {
        return FloatV(x00) * w00 + FloatV(x01) * w01 + FloatV(x10) * w10 + FloatV(x11) * w11;
      };
      blend(a0.sun.r, b.sun.r, c.sun.r, d.sun.r).store(sun_r + l);
      blend(a0.sun.g, b.sun.g, c.sun.g, d.sun.g).store(sun_g + l);
      blend(a0.sun.b, b.sun.b, c.sun.b, d.sun.b).store(sun_b + l);
      blend(a0.sky.r, b.sky.r, c.sky.r, d.sky.r).store(sky_r + l);
      blend(a0.sky.g, b.sky.g, c.sky.g, d.sky.g).store(sky_g + l);
      blend(a0.sky.b, b.sky.b, c.sky.b, d.sky.b).store(sky_b + l);
      continue;
    }
    i.store(fi), j.store(fj), fa.store(wa), fm.store(wm);
    for (int k = 0; k < FloatV::kLanes; ++k) {
      const Entry* e = &values_[static_cast<std::size_t>(fi[k]) * kMuS + static_cast<std::size_t>(fj[k])];
      const float fa = wa[k], fm = wm[k];
      const float w00 = (1 - fa) * (1 - fm), w01 = (1 - fa) * fm, w10 = fa * (1 - fm), w11 = fa * fm;
      const Entry &a0 = e[0], &b = e[1], &c = e[kMuS], &d = e[kMuS + 1];
      const Rgb s = a0.sun * w00 + b.sun * w01 + c.sun * w10 + d.sun * w11;
      const Rgb k2 = a0.sky * w00 + b.sky * w01 + c.sky * w10 + d.sky * w11;
      sun_r[l + k] = s.r, sun_g[l + k] = s.g, sun_b[l + k] = s.b;
      sky_r[l + k] = k2.r, sky_g[l + k] = k2.g, sky_b[l + k] = k2.b;
    }
  }
}

void Lighting::radiance_lanes(const SurfaceLanes& s, const glm::vec3& sun, float* r, float* g, float* b) const {
  const int n = (s.count + kMaxFloatLanes - 1) & ~(kMaxFloatLanes - 1);
  const FloatV sx(sun.x), sy(sun.y), sz(sun.z), half(0.5f), one(1.0f), zero(0.0f), inv_pi(static_cast<float>(1.0 / kPi));
  for (int l = 0; l < n; l += FloatV::kLanes) {
    const FloatV ux = FloatV::load(s.up_x + l), uy = FloatV::load(s.up_y + l), uz = FloatV::load(s.up_z + l);
    alignas(32) float mu_s[FloatV::kLanes];
    (ux * sx + uy * sy + uz * sz).store(mu_s);
    alignas(32) float sun_r[FloatV::kLanes], sun_g[FloatV::kLanes], sun_b[FloatV::kLanes];
    alignas(32) float sky_r[FloatV::kLanes], sky_g[FloatV::kLanes], sky_b[FloatV::kLanes];
    table_.lookup_lanes(s.altitude_m + l, mu_s, FloatV::kLanes, sun_r, sun_g, sun_b, sky_r, sky_g, sky_b);
    const FloatV nx = FloatV::load(s.normal_x + l), ny = FloatV::load(s.normal_y + l), nz = FloatV::load(s.normal_z + l);
    // L0 = albedo / pi (E_sun max(0, n . s) V + E_sky (1 + n . up) / 2), as radiance().
    const FloatV n_dot_s = nx * sx + ny * sy + nz * sz;
    const FloatV sky_view = half * (one + (nx * ux + ny * uy + nz * uz));
    const FloatV direct = select((FloatV::load(s.sun_visible + l) > zero) & (n_dot_s > zero), n_dot_s, zero);
    (FloatV::load(s.albedo_r + l) * (FloatV::load(sky_r) * sky_view + FloatV::load(sun_r) * direct) * inv_pi).store(r + l);
    (FloatV::load(s.albedo_g + l) * (FloatV::load(sky_g) * sky_view + FloatV::load(sun_g) * direct) * inv_pi).store(g + l);
    (FloatV::load(s.albedo_b + l) * (FloatV::load(sky_b) * sky_view + FloatV::load(sun_b) * direct) * inv_pi).store(b + l);
  }
}

}  // namespace skyrender
