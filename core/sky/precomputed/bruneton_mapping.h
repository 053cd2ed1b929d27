#pragma once
// The non-linear table coordinates of Bruneton 2017 ("Precomputed atmospheric scattering", the
// 2017 revision of Bruneton & Neyret 2008), from the state of a view ray (its start radius r, view
// cosine mu, sun cosine mu_s, view-sun cosine nu) to table coordinates u in [0, 1]:
//
//   rho = sqrt(r^2 - R_g^2),  H = sqrt(R_t^2 - R_g^2)           (the horizon distances)
//   u_r  = rho / H                                               dense near the ground, where the
//                                                                horizon radiance changes within metres
//   u_mu: two halves, one per kind of ray, so that no interpolation crosses the ground/sky
//         discontinuity at the geometric horizon mu_h = -rho / r:
//     sky half   (ray to the top):   x = (d_top - (R_t - r)) / (rho + H - (R_t - r)), 0 at the zenith,
//                                    1 on the horizon ray;
//     ground half (ray to the ground): x = (d_ground - (r - R_g)) / (rho - (r - R_g)), 0 at the nadir,
//                                    1 on the horizon ray;
//     both linear in the distance to the ray's end, which puts half the nodes within a few degrees
//     of the horizon, where the radiance changes fastest;
//   u_mu_s = max(1 - a / A, 0) / (1 + a), a = (d_s - d_min) / (d_max - d_min), d_s = distance to the
//         top from the ground along mu_s, d_min = R_t - R_g, d_max = H, A the same a at
//         mu_s_min: Bruneton's mapping, denser near the horizon and clamped at mu_s_min (the
//         table stops there: the sky is dark below);
//   u_nu = acos(nu) / pi: uniform in the angle to the sun (Bruneton's is linear in nu, which is
//         25 times coarser than this at 10 deg from the sun; the single Mie scattering is not
//         tabulated with its phase anyway, see scattering_table_4d.h).
//
// Every function comes as a template on the float type: double when the tables are built, float
// per pixel (the same formula).
#include <algorithm>
#include <cmath>

namespace skyrender {

struct BrunetonRadii {
  double ground_m = 6360e3, top_m = 6420e3;
  double horizon_top_m() const { return std::sqrt(top_m * top_m - ground_m * ground_m); }  // H
};

// u_r = rho / H.
template <class F>
F unit_from_radius(F r, F ground, F horizon_top) {
  const F rho = std::sqrt(std::max(F(0), r * r - ground * ground));
  return std::clamp(rho / horizon_top, F(0), F(1));
}
inline double radius_from_unit(double u, const BrunetonRadii& b) {
  const double rho = u * b.horizon_top_m();
  return std::sqrt(rho * rho + b.ground_m * b.ground_m);
}

// Whether the ray (r, mu) meets the ground: mu < mu_h = -sqrt(1 - (R_g / r)^2).
template <class F>
bool ray_meets_ground(F r, F mu, F ground) {
  return mu < F(0) && r * r * (mu * mu - F(1)) + ground * ground >= F(0);
}

// x of the half of u_mu the ray belongs to (see the file comment), in [0, 1].
template <class F>
F unit_from_view_cosine(F r, F mu, bool meets_ground, F ground, F top, F horizon_top) {
  const F rho = std::sqrt(std::max(F(0), r * r - ground * ground));
  const F r_mu = r * mu;
  if (meets_ground) {
    const F disc = std::max(F(0), r_mu * r_mu - r * r + ground * ground);
    const F d = -r_mu - std::sqrt(disc);
    const F d_min = r - ground, d_max = rho;
    return d_max == d_min ? F(0) : std::clamp((d - d_min) / (d_max - d_min), F(0), F(1));
  }
  const F disc = std::max(F(0), r_mu * r_mu - r * r + top * top);
  const F d = std::max(F(0), -r_mu + std::sqrt(disc));
  const F d_min = top - r, d_max = rho + horizon_top;
  return d_max == d_min ? F(0) : std::clamp((d - d_min) / (d_max - d_min), F(0), F(1));
}
// The inverse: mu of the node x of a half.
inline double view_cosine_from_unit(double x, double r, bool meets_ground, const BrunetonRadii& b) {
  const double H = b.horizon_top_m();
  const double rho = std::sqrt(std::max(0.0, r * r - b.ground_m * b.ground_m));
  if (meets_ground) {
    const double d = (r - b.ground_m) + x * (rho - (r - b.ground_m));
    return d <= 0.0 ? -1.0 : std::clamp(-(rho * rho + d * d) / (2.0 * r * d), -1.0, 1.0);
  }
  const double d = (b.top_m - r) + x * (rho + H - (b.top_m - r));
  return d <= 0.0 ? 1.0 : std::clamp((H * H - rho * rho - d * d) / (2.0 * r * d), -1.0, 1.0);
}

// u_mu_s (Bruneton 2017, GetTextureCoordFromUnitRange aside).
template <class F>
F unit_from_sun_cosine(F mu_s, F mu_s_min, F ground, F top, F horizon_top) {
  auto to_top = [&](F m) { return -ground * m + std::sqrt(std::max(F(0), ground * ground * (m * m - F(1)) + top * top)); };
  const F d_min = top - ground, d_max = horizon_top;
  const F a = (to_top(mu_s) - d_min) / (d_max - d_min);
  const F A = (to_top(mu_s_min) - d_min) / (d_max - d_min);
  return std::clamp(std::max(F(1) - a / A, F(0)) / (F(1) + a), F(0), F(1));
}
inline double sun_cosine_from_unit(double u, double mu_s_min, const BrunetonRadii& b) {
  const double H = b.horizon_top_m(), d_min = b.top_m - b.ground_m, d_max = H;
  const double D = -b.ground_m * mu_s_min + std::sqrt(b.ground_m * b.ground_m * (mu_s_min * mu_s_min - 1.0) + b.top_m * b.top_m);
  const double A = (D - d_min) / (d_max - d_min);
  const double a = (A - u * A) / (1.0 + u * A);
  const double d = d_min + std::min(a, A) * (d_max - d_min);
  return d == 0.0 ? 1.0 : std::clamp((H * H - d * d) / (2.0 * b.ground_m * d), -1.0, 1.0);
}

}  // namespace skyrender
