#include "core/radiative/ray_integrator.h"

#include <algorithm>
#include <cmath>

#include "core/common/math_constants.h"
#include "core/radiative/spectral_clones.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

constexpr double kInvisible = 1e-6;  // transmittance below which the rest of the ray is dropped

// 2-point Gauss-Legendre on [-1, 1]: +-1/sqrt(3), weights 1.
constexpr double kGl2 = 0.57735026918962576451;

// Bilinear / linear interpolation helpers over continuous indices.
struct Lerp {
  int i;
  float f;
  Lerp(double u, int n) {
    i = std::min(static_cast<int>(u), n - 2);
    f = static_cast<float>(u - i);
  }
};

// The interval of t in which the point x0 + t v is in the Earth's shadow (the sun's ray from it
// meets the ground sphere): inside the cylinder of radius R_g around the axis through the centre
// along s, on the night side x . s < 0. Returns an empty interval (a > b) when there is none.
void shadow_interval(double r, double mu, double mu_s, double nu, double Rg, double& t0, double& t1) {
  t0 = 1.0;
  t1 = -1.0;
  // Frame: observer at (0, 0, r), view v = (sqrt(1-mu^2), 0, mu), sun s with v . s = nu.
  const double sv = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  double sx = sv > 1e-9 ? (nu - mu * mu_s) / sv : std::sqrt(std::max(0.0, 1.0 - mu_s * mu_s));
  sx = std::clamp(sx, -1.0, 1.0);
  // x(t) . s = r mu_s + t nu; the part of x(t) across s: b + t a.
  const double ax = sv - nu * sx, ay = -nu * std::sqrt(std::max(0.0, 1.0 - mu_s * mu_s - sx * sx)), az = mu - nu * mu_s;
  const double bx = -r * mu_s * sx, by = -r * mu_s * std::sqrt(std::max(0.0, 1.0 - mu_s * mu_s - sx * sx)),
               bz = r - r * mu_s * mu_s;
  const double A = ax * ax + ay * ay + az * az, B = ax * bx + ay * by + az * bz, C = bx * bx + by * by + bz * bz - Rg * Rg;
  double c0, c1;  // inside the cylinder
  if (A < 1e-12) {
    if (C >= 0.0) return;
    c0 = -1e30;
    c1 = 1e30;
  } else {
    const double disc = B * B - A * C;
    if (disc <= 0.0) return;
    const double q = std::sqrt(disc);
    c0 = (-B - q) / A;
    c1 = (-B + q) / A;
  }
  // Night side: r mu_s + t nu < 0.
  double h0 = -1e30, h1 = 1e30;
  if (nu > 1e-12) h1 = -r * mu_s / nu;
  else if (nu < -1e-12) h0 = -r * mu_s / nu;
  else if (mu_s >= 0.0) return;
  t0 = std::max(c0, h0);
  t1 = std::min(c1, h1);
}

}  // namespace

RayIntegrator::RayIntegrator(const Atmosphere& atmosphere, const TableGrid& grid, double step_scale)
    : atm_(atmosphere),
      grid_(grid),
      step_scale_(step_scale),
      Rg_(atmosphere.ground_radius_m()),
      Rt_(atmosphere.top_radius_m()),
      beta_r_(atmosphere.rayleigh_scattering_ground()),
      beta_a_ext_(atmosphere.aerosol_extinction_ground()),
      beta_a_sca_(atmosphere.aerosol_extinction_ground() * atmosphere.aerosol_single_scattering_albedo()),
      sigma_o3_(atmosphere.ozone_absorption_peak()),
      sun_(solar_irradiance_W_m2_nm()) {
  sigma_r_max_ = beta_r_.max();
  sigma_a_max_ = beta_a_ext_.max();
  sigma_o3_max_ = sigma_o3_.max();
}

FloatSpectrum RayIntegrator::optical_depth_f(float molecular_m, float aerosol_m, float ozone_m) const {
  FloatSpectrum tau;
  for (std::size_t i = 0; i < kSpectrumSamples; ++i)
    tau.v[i] = beta_r_.v[i] * molecular_m + beta_a_ext_.v[i] * aerosol_m + sigma_o3_.v[i] * ozone_m;
  return tau;
}

FloatSpectrum RayIntegrator::optical_depth(const OpticalColumns& c) const {
  return optical_depth_f(static_cast<float>(c.molecular_m), static_cast<float>(c.aerosol_m), static_cast<float>(c.ozone_m));
}

FloatSpectrum RayIntegrator::sun_irradiance(double r_m, double mu_s) const {
  if (atm_.ray_hits_ground(r_m, mu_s)) return FloatSpectrum(0.0f);
  return sun_ * exp_neg(optical_depth(atm_.column_table().to_top(r_m, mu_s)));
}

FloatSpectrum RayIntegrator::ground_irradiance(double mu_s_ground, const LightSources& sources) const {
  FloatSpectrum e(0.0f);
  if (sources.ground_direct_sun && mu_s_ground > 0.0)
    e = sun_irradiance(Rg_, mu_s_ground) * static_cast<float>(mu_s_ground);  // E_sun T cos(theta_s)
  if (sources.ground_sky && !sources.ground_sky->empty()) {
    const Lerp s(grid_.mu_s_index(mu_s_ground), grid_.sizes().mu_s);
    e.add_scaled((*sources.ground_sky)[s.i], 1.0f - s.f);
    e.add_scaled((*sources.ground_sky)[s.i + 1], s.f);
  }
  return e;
}

float RayIntegrator::interpolation_shape(double nu) const {
  return static_cast<float>(aerosol_interpolation_shape(atm_.parameters().aerosol_g, nu));
}

DensityLookup RayIntegrator::density_lookup(double r_m, double mu, double mu_s, double nu, float shape) const {
  const TableSizes& n = grid_.sizes();
  // Outgoing direction in the point's sun frame: o = (o_x, o_y, mu), o_x = (nu - mu mu_s) / sin(theta_s).
  const double ss = std::sqrt(std::max(0.0, 1.0 - mu_s * mu_s));
  const double sv2 = std::max(0.0, 1.0 - mu * mu);
  const double ox = ss > 1e-6 ? std::clamp((nu - mu * mu_s) / ss, -std::sqrt(sv2), std::sqrt(sv2)) : std::sqrt(sv2);
  const double oy2 = std::max(0.0, sv2 - ox * ox);
  const double cos_phi = sv2 > 1e-12 ? std::clamp(ox / std::sqrt(sv2), -1.0, 1.0) : 1.0;
  const Lerp R(grid_.r_index(r_m), n.r), S(grid_.mu_s_index(mu_s), n.mu_s), M(grid_.mu_index(mu), n.mu),
      P(grid_.phi_index(std::acos(cos_phi)), n.phi);
  DensityLookup at;
  const std::size_t node = static_cast<std::size_t>(R.i) * n.mu_s + S.i;
  at.moments = static_cast<std::uint32_t>(node);
  at.aerosol = static_cast<std::uint32_t>((node * n.mu + M.i) * n.phi + P.i);
  at.f_r = R.f;
  at.f_mu_s = S.f;
  at.f_mu = M.f;
  at.f_phi = P.f;
  at.cxx = static_cast<float>(ox * ox);
  at.cyy = static_cast<float>(oy2);
  at.czz = static_cast<float>(mu * mu);
  at.cxz = static_cast<float>(2.0 * ox * mu);
  const double z = r_m - Rg_;
  at.molecular = static_cast<float>(atm_.molecular_density(z));
  at.aerosol_shaped = static_cast<float>(atm_.aerosol_density(z)) * shape;
  return at;
}

SKYRENDER_SPECTRAL_CLONES
FloatSpectrum RayIntegrator::scattering_density(const ScatteringTables& field, const DensityLookup& at) const {
  const TableSizes& n = grid_.sizes();
  // Strides of the tables: moments [r][mu_s], aerosol [r][mu_s][mu][phi].
  const std::size_t m_r = n.mu_s, a_phi = 1, a_mu = n.phi, a_mu_s = a_mu * n.mu, a_r = a_mu_s * n.mu_s;
  // Rayleigh: 3/(16 pi) (m0 + o^T M o), moments bilinear in (r, mu_s); A_M / S quadrilinear.
  FloatSpectrum rayleigh(0.0f), aerosol(0.0f);
  const float k = static_cast<float>(3.0 / (16.0 * kPi));
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      const float w = (a ? at.f_r : 1.0f - at.f_r) * (b ? at.f_mu_s : 1.0f - at.f_mu_s);
      if (w == 0.0f) continue;
      const RadianceMoments& m = field.moments[at.moments + a * m_r + b];
      for (std::size_t i = 0; i < kSpectrumSamples; ++i)
        rayleigh.v[i] += w * k * (m.m0.v[i] + at.cxx * m.xx.v[i] + at.cyy * m.yy.v[i] + at.czz * m.zz.v[i] + at.cxz * m.xz.v[i]);
      for (int c = 0; c < 2; ++c) {
        for (int d = 0; d < 2; ++d) {
          const float w4 = w * (c ? at.f_mu : 1.0f - at.f_mu) * (d ? at.f_phi : 1.0f - at.f_phi);
          if (w4 == 0.0f) continue;
          aerosol.add_scaled(field.aerosol[at.aerosol + a * a_r + b * a_mu_s + c * a_mu + d * a_phi], w4);
        }
      }
    }
  }
  FloatSpectrum j;
  for (std::size_t i = 0; i < kSpectrumSamples; ++i)
    j.v[i] = at.molecular * beta_r_.v[i] * rayleigh.v[i] + at.aerosol_shaped * beta_a_sca_.v[i] * aerosol.v[i];
  return j;
}

FloatSpectrum RayIntegrator::multiple_scattering_density(const ScatteringTables& field, double r_m, double mu,
                                                         double mu_s, double nu) const {
  // The table holds A_M / S(nu) (scattering_tables.h): the shape goes back at this point's exact nu.
  return scattering_density(field, density_lookup(r_m, mu, mu_s, nu, interpolation_shape(nu)));
}

double RayIntegrator::RaySetup::radius_at(double t) const { return std::sqrt(std::max(0.0, (t - t_p) * (t - t_p) + p2)); }

RayIntegrator::RaySetup RayIntegrator::setup(double r, double mu, double mu_s, double nu, double length_m,
                                             bool with_shadow, bool include_ground,
                                             const std::vector<double>* stops) const {
  RaySetup s;
  s.r = std::clamp(r, Rg_, Rt_);
  s.mu = std::clamp(mu, -1.0, 1.0);
  s.mu_s = std::clamp(mu_s, -1.0, 1.0);
  s.nu = std::clamp(nu, -1.0, 1.0);
  const bool hits_ground = atm_.ray_hits_ground(s.r, s.mu);
  const double boundary = atm_.distance_to_boundary_m(s.r, s.mu);
  s.d = std::clamp(length_m, 0.0, boundary);
  s.ends_on_ground = hits_ground && length_m >= boundary;
  s.empty = !(s.d > 0.0) && !(s.ends_on_ground && include_ground);
  if (s.empty) return s;

  // Along the ray: radius^2 = (t - t_p)^2 + p^2.
  s.t_p = -s.r * s.mu;
  s.p2 = s.r * s.r * (1.0 - s.mu * s.mu);
  s.breaks = {0.0, s.d};
  if (s.t_p > 0.0 && s.t_p < s.d) s.breaks.push_back(s.t_p);
  if (with_shadow) {
    shadow_interval(s.r, s.mu, s.mu_s, s.nu, Rg_, s.sh0, s.sh1);
    for (double t : {s.sh0, s.sh1})
      if (s.sh0 < s.sh1 && t > 0.0 && t < s.d) s.breaks.push_back(t);
  }
  for (double z : {kOzoneBottom_m, kOzonePeak_m, kOzoneTop_m}) {
    const double rb = Rg_ + z, disc = rb * rb - s.p2;
    if (disc < 0.0) continue;
    for (double t : {s.t_p - std::sqrt(disc), s.t_p + std::sqrt(disc)})
      if (t > 0.0 && t < s.d) s.breaks.push_back(t);
  }
  if (stops)
    for (double t : *stops)
      if (t > 0.0 && t < s.d) s.breaks.push_back(t);
  std::sort(s.breaks.begin(), s.breaks.end());
  return s;
}

// Columns between a and b on the ray: 2-point Gauss-Legendre.
OpticalColumns RayIntegrator::columns_between(const RaySetup& s, double a, double b) const {
  OpticalColumns c;
  const double h = 0.5 * (b - a), m = 0.5 * (a + b);
  for (double x : {-kGl2, kGl2}) {
    const double z = s.radius_at(m + h * x) - Rg_;
    c.molecular_m += h * atm_.molecular_density(z);
    c.aerosol_m += h * atm_.aerosol_density(z);
    c.ozone_m += h * atm_.ozone_density(z);
  }
  return c;
}

template <class Step>
SKYRENDER_ALWAYS_INLINE inline bool RayIntegrator::march(const RaySetup& s, Step&& step) const {
  OpticalColumns col_a;
  double t_a = 0.0;
  for (std::size_t piece = 0; piece + 1 < s.breaks.size(); ++piece) {
    const double pa = s.breaks[piece], pb = s.breaks[piece + 1];
    if (pb <= pa) continue;
    const bool ascending = 0.5 * (pa + pb) >= s.t_p;
    const double r_end = s.radius_at(pb);
    while (t_a < pb) {
      // Next node: altitude step 600 m + 0.3 z, length step one blue mean free path.
      const double ra = s.radius_at(t_a), za = ra - Rg_;
      const double dz = ascending ? step_scale_ * (600.0 + 0.3 * za) : step_scale_ * (600.0 + 0.3 * za) / (1.0 + 0.3 * step_scale_);
      const double z_low = ascending ? za : std::max(0.0, za - dz);
      const double sigma = sigma_r_max_ * atm_.molecular_density(z_low) + sigma_a_max_ * atm_.aerosol_density(z_low) +
                           sigma_o3_max_ * atm_.ozone_density(z_low);
      double t_b = std::min(pb, t_a + step_scale_ / std::max(sigma, 1e-12));
      const double r_next = ascending ? ra + dz : std::max(ra - dz, r_end);
      const double t_alt = s.t_p + (ascending ? 1.0 : -1.0) * std::sqrt(std::max(0.0, r_next * r_next - s.p2));
      if (t_alt > t_a) t_b = std::min(t_b, t_alt);
      if (pb - t_b < 1e-3 * (t_b - t_a)) t_b = pb;  // no sliver interval at the piece's end
      const double t_m = 0.5 * (t_a + t_b);
      const OpticalColumns col_m = col_a + columns_between(s, t_a, t_m);
      const OpticalColumns col_b = col_m + columns_between(s, t_m, t_b);
      const bool opaque = step(t_a, t_m, t_b, col_a, col_m, col_b, s.lit(t_m));
      t_a = t_b;
      col_a = col_b;
      if (opaque) return true;
    }
  }
  return false;
}

SKYRENDER_SPECTRAL_CLONES
RayAnswer RayIntegrator::integrate(double r_in, double mu_in, double mu_s_in, double nu_in, double length_m,
                                   const LightSources& src, bool include_ground, const RayStepObserver* observer,
                                   const std::vector<double>* stops) const {
  const RaySetup s = setup(r_in, mu_in, mu_s_in, nu_in, length_m, src.single_scattering, include_ground, stops);
  RayAnswer out;
  out.length_m = s.d;
  out.ends_on_ground = s.ends_on_ground;
  if (s.empty) return out;
  const double r = s.r, mu = s.mu, mu_s = s.mu_s, nu = s.nu;

  // Per ray: single-scattering source spectra, E_sun beta(0) P(nu), and the interpolation shape
  // S(nu) of the tables (nu is the same all along).
  FloatSpectrum src_r, src_a;
  if (src.single_scattering) {
    src_r = sun_ * beta_r_ * static_cast<float>(Atmosphere::rayleigh_phase(nu));
    src_a = sun_ * beta_a_sca_ * static_cast<float>(atm_.aerosol_phase(nu));
  }
  const bool field = src.field && src.field->has_multiple_scattering();
  const float shape = field ? interpolation_shape(nu) : 0.0f;

  // f(t) = T(0, t) J(t) at a node, given the columns from the start and whether the sun is up;
  // the transmittance T(0, t) goes to *trans_out if asked for. Why optional: single scattering
  // needs T only through T(0, t) T_sun, one exponential, so the middle nodes of its intervals
  // (whose T no one reads) skip the other.
  auto eval = [&](double t, const OpticalColumns& col, bool lit, FloatSpectrum* trans_out) SKYRENDER_ALWAYS_INLINE {
    const double rt = std::max(s.radius_at(t), Rg_);
    const double mut = std::clamp((r * mu + t) / rt, -1.0, 1.0);
    const double must = std::clamp((r * mu_s + t * nu) / rt, -1.0, 1.0);
    const FloatSpectrum tau = optical_depth(col);
    FloatSpectrum transmittance;
    if (field || trans_out) transmittance = exp_neg(tau);
    if (trans_out) *trans_out = transmittance;
    FloatSpectrum f(0.0f);
    if (src.single_scattering && lit) {
      const double z = rt - Rg_;
      const float nr = static_cast<float>(atm_.molecular_density(z)), na = static_cast<float>(atm_.aerosol_density(z));
      const FloatSpectrum tau_sun = optical_depth(atm_.column_table().to_top(rt, must));
      for (std::size_t i = 0; i < kSpectrumSamples; ++i)
        f.v[i] = exp_neg(tau.v[i] + tau_sun.v[i]) * (nr * src_r.v[i] + na * src_a.v[i]);
    }
    if (field) f.add_scaled(scattering_density(*src.field, density_lookup(rt, mut, must, nu, shape)) * transmittance, 1.0f);
    return f;
  };

  FloatSpectrum trans_a(1.0f), f_a(0.0f), trans_b;
  bool lit_a = true, have_f_a = false;
  const bool stopped = march(s, [&](double t_a, double t_m, double t_b, const OpticalColumns& col_a,
                                    const OpticalColumns& col_m, const OpticalColumns& col_b, bool lit)
                                    SKYRENDER_ALWAYS_INLINE {
    if (!have_f_a || lit != lit_a) f_a = eval(t_a, col_a, lit, &trans_a);
    const FloatSpectrum f_m = eval(t_m, col_m, lit, nullptr);
    const FloatSpectrum f_b = eval(t_b, col_b, lit, &trans_b);
    // Simpson: (h / 6) (f_a + 4 f_m + f_b).
    const float h6 = static_cast<float>((t_b - t_a) / 6.0);
    for (std::size_t i = 0; i < kSpectrumSamples; ++i) out.inscatter.v[i] += h6 * (f_a.v[i] + 4.0f * f_m.v[i] + f_b.v[i]);
    trans_a = trans_b;
    f_a = f_b;
    lit_a = lit;
    have_f_a = true;
    if (observer) (*observer)(t_b, out.inscatter, col_b);
    return trans_a.max() < kInvisible;
  });
  if (stopped) {
    out.transmittance = FloatSpectrum(0.0f);
    return out;
  }
  out.transmittance = trans_a;
  if (out.ends_on_ground && include_ground) {
    const double mu_s_ground = std::clamp((r * mu_s + s.d * nu) / Rg_, -1.0, 1.0);
    const float k = static_cast<float>(atm_.parameters().ground_albedo / kPi);  // Lambert: L = (albedo / pi) E
    out.inscatter.add_scaled(ground_irradiance(mu_s_ground, src) * out.transmittance, k);
  }
  return out;
}

TracedRay RayIntegrator::trace(double r_in, double mu_in, double mu_s_in, double nu_in, double length_m,
                               bool include_ground, std::vector<TracedNode>& nodes) const {
  const RaySetup s = setup(r_in, mu_in, mu_s_in, nu_in, length_m, false, include_ground, nullptr);
  TracedRay ray;
  ray.first = static_cast<std::uint32_t>(nodes.size());
  if (s.empty) return ray;
  const float shape = interpolation_shape(s.nu);
  // The node at t with columns col from the start, as integrate()'s eval() reads it.
  auto node = [&](double t, const OpticalColumns& col, float h6) {
    const double rt = std::max(s.radius_at(t), Rg_);
    const double mut = std::clamp((s.r * s.mu + t) / rt, -1.0, 1.0);
    const double must = std::clamp((s.r * s.mu_s + t * s.nu) / rt, -1.0, 1.0);
    TracedNode n;
    n.at = density_lookup(rt, mut, must, s.nu, shape);
    n.molecular_m = static_cast<float>(col.molecular_m);
    n.aerosol_m = static_cast<float>(col.aerosol_m);
    n.ozone_m = static_cast<float>(col.ozone_m);
    n.h6_m = h6;
    nodes.push_back(n);
  };
  ray.stopped = march(s, [&](double t_a, double t_m, double t_b, const OpticalColumns& col_a, const OpticalColumns& col_m,
                             const OpticalColumns& col_b, bool) {
    if (nodes.size() == ray.first) node(t_a, col_a, 0.0f);
    node(t_m, col_m, static_cast<float>((t_b - t_a) / 6.0));
    node(t_b, col_b, 0.0f);
    return exp_neg(optical_depth(col_b)).max() < kInvisible;  // the same test as integrate()'s
  });
  ray.count = static_cast<std::uint32_t>(nodes.size()) - ray.first;
  ray.adds_ground = s.ends_on_ground && include_ground;
  ray.mu_s_ground = std::clamp((s.r * s.mu_s + s.d * s.nu) / Rg_, -1.0, 1.0);
  return ray;
}

SKYRENDER_SPECTRAL_CLONES
FloatSpectrum RayIntegrator::read(const TracedRay& ray, const std::vector<TracedNode>& nodes, const LightSources& src) const {
  const bool field = src.field && src.field->has_multiple_scattering();
  // f = T(0, t) J(t) at a node, and its transmittance T.
  auto value = [&](const TracedNode& n, FloatSpectrum& transmittance) SKYRENDER_ALWAYS_INLINE {
    transmittance = exp_neg(optical_depth_f(n.molecular_m, n.aerosol_m, n.ozone_m));
    return field ? scattering_density(*src.field, n.at) * transmittance : FloatSpectrum(0.0f);
  };
  FloatSpectrum out(0.0f), trans(1.0f), trans_m;
  if (ray.count > 0) {
    const TracedNode* n = &nodes[ray.first];
    FloatSpectrum f_a = value(n[0], trans);
    for (std::uint32_t k = 1; k + 1 < ray.count; k += 2) {
      const FloatSpectrum f_m = value(n[k], trans_m), f_b = value(n[k + 1], trans);
      const float h6 = n[k].h6_m;
      for (std::size_t i = 0; i < kSpectrumSamples; ++i) out.v[i] += h6 * (f_a.v[i] + 4.0f * f_m.v[i] + f_b.v[i]);
      f_a = f_b;
    }
  }
  if (ray.stopped) return out;
  if (ray.adds_ground) {
    const float k = static_cast<float>(atm_.parameters().ground_albedo / kPi);  // Lambert: L = (albedo / pi) E
    out.add_scaled(ground_irradiance(ray.mu_s_ground, src) * trans, k);
  }
  return out;
}

}  // namespace skyrender
