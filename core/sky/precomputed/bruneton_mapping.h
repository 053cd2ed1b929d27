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
//   u_mu_s: piecewise linear in the sun's zenith angle, denser around sunset, clamped at mu_s_min
//         (the table stops there: the sky is dark below); not Bruneton's (see the function);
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

// u_mu_s: piecewise linear in the sun's zenith angle theta_s, 40 % of the axis for 0-70 deg and 60 %
// for 70 deg to the table's last sun (acos mu_s_min): with 32 nodes, 5.6 deg apart in the day and
// 1.7 deg around sunset, where the sky changes fastest with the sun. Why not Bruneton's
// max(1 - a / A, 0) / (1 + a): it gives the sun zenith angles 0-40 deg less than one of 32
// intervals, and the forward peak P_M(nu) at the pixel's nu then multiplies a single-Mie part
// interpolated from suns 40 deg apart (the zenith sky at 2-4 km with the sun at 30 deg came out
// 2.5-4.5 times too dark). Why not uniform in angle (3.3 deg apart): the twilight sky (sun 93 deg)
// was then 35-40 % off.
inline constexpr double kSunKnee_rad = 70.0 * 3.14159265358979323846 / 180.0;
inline constexpr double kSunKneeUnit = 0.4;
inline double unit_from_sun_angle(double theta, double theta_max) {
  const double u = theta < kSunKnee_rad ? kSunKneeUnit * theta / kSunKnee_rad
                                        : kSunKneeUnit + (1.0 - kSunKneeUnit) * (theta - kSunKnee_rad) / (theta_max - kSunKnee_rad);
  return std::clamp(u, 0.0, 1.0);
}
inline double unit_from_sun_cosine(double mu_s, double mu_s_min) {
  return unit_from_sun_angle(std::acos(std::clamp(mu_s, -1.0, 1.0)), std::acos(mu_s_min));
}
inline double sun_cosine_from_unit(double u, double mu_s_min, const BrunetonRadii&) {
  const double theta_max = std::acos(mu_s_min);
  const double theta = u < kSunKneeUnit ? u / kSunKneeUnit * kSunKnee_rad
                                        : kSunKnee_rad + (u - kSunKneeUnit) / (1.0 - kSunKneeUnit) * (theta_max - kSunKnee_rad);
  return std::cos(theta);
}

}  // namespace skyrender
