#include "core/radiative/multiple_scattering.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/common/math_constants.h"
#include "core/radiative/ray_integrator.h"
#include "core/radiative/spectral_clones.h"

namespace skyrender {
namespace {

constexpr int kMaxOrders = 40;
constexpr double kTailTolerance = 0.01;

// Gauss-Legendre nodes and weights on [a, b] (Newton on the Legendre recurrence).
void gauss_legendre(int n, double a, double b, std::vector<double>& x, std::vector<double>& w) {
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x.push_back(0.5 * (a + b) + 0.5 * (b - a) * z);
    w.push_back((b - a) / ((1.0 - z * z) * dp * dp));
  }
}

// The incoming directions' zenith cosines and weights (times the azimuth weight 2 pi / N_phi) at
// one radius.
struct ZenithQuadrature {
  std::vector<double> mu, w;
  std::vector<double> lo, hi;  // each node's cell in mu: the weights tile each segment
};

// Appends an n-point rule on [a, b] and its cells (the nodes come out in decreasing mu).
void append_segment(ZenithQuadrature& q, int n, double a, double b) {
  const std::size_t first = q.mu.size();
  gauss_legendre(n, a, b, q.mu, q.w);
  double top = b;
  for (std::size_t i = first; i < q.mu.size(); ++i) {
    q.hi.push_back(top);
    top -= q.w[i];
    q.lo.push_back(top);
  }
}

// The ground segment of the coarse quadrature (orders >= 3) has 4 nodes crowding toward the horizon:
// mu = mu_h - (1 + mu_h) y^2 (below). Why: the distance to the ground, d(mu) = -r mu -
// sqrt(r^2 mu^2 - (r^2 - R_g^2)), has a square-root singularity at the horizon, d ~ rho -
// sqrt(2 r rho (mu_h - mu)), and the radiance of the ground seen through the haze is a smooth
// function of d (bright haze over the tangent's tens of km, the dark ground, albedo 0.1, toward the
// nadir), so L(mu) rises like a square root within a few hundredths of mu_h; in y it is smooth. The
// 3 Gauss-Legendre nodes the coarse quadrature had (the nearest 0.11 of the segment from the
// horizon) were what the refined-tables convergence test found unconverged (docs/reference-solver.md,
// "Convergence"). Measured against 24-node rules (Gauss-Legendre and y^2 agree within 0.06 %),
// luminance of 16 views at 0, 1 and 6 km, worst error: version 2 (6 + 3 Gauss-Legendre nodes) -1.18 %
// (T = 3) / -1.46 % (T = 10); this rule for orders >= 3 with the full quadrature's 6 Gauss-Legendre
// nodes for orders 1-2: -0.20 / +0.19 % (crowding those as well, 8 nodes: -0.12 / +0.19 %, for ~5 %
// more precomputation; 3 crowded coarse nodes: -0.71 / -1.25 %).
constexpr double kGroundCrowding = 2.0;

// Appends an n-point rule on [a, b] whose nodes crowd toward b: Gauss-Legendre in y over [0, 1]
// with mu = b - (b - a) y^p, weights (b - a) p y^(p - 1) w_y (for p = 2 exact for polynomials in
// mu of degree <= n - 1, and for a + b sqrt(b - mu) as well), the nodes in decreasing mu and the
// cells tiling [a, b] as above.
void append_segment_crowded_at_top(ZenithQuadrature& q, int n, double a, double b, double p) {
  std::vector<double> y, wy;
  gauss_legendre(n, 0.0, 1.0, y, wy);  // y decreasing: reverse for decreasing mu
  double top = b;
  for (int i = n - 1; i >= 0; --i) {
    const double w = (b - a) * p * std::pow(y[i], p - 1.0) * wy[i];
    q.mu.push_back(b - (b - a) * std::pow(y[i], p));
    q.w.push_back(w);
    q.hi.push_back(top);
    top -= w;
    q.lo.push_back(top);
  }
}

// crowding: the ground segment's exponent p (1 = Gauss-Legendre in mu).
ZenithQuadrature zenith_quadrature(const TableSizes& n, double mu_h, double crowding) {
  ZenithQuadrature q;
  if (crowding != 1.0) append_segment_crowded_at_top(q, n.quad_down, -1.0, mu_h, crowding);
  else append_segment(q, n.quad_down, -1.0, mu_h);
  if (mu_h < 0.0) append_segment(q, n.quad_limb, mu_h, 0.0);
  append_segment(q, n.quad_up, 0.0, 1.0);
  for (double& w : q.w) w *= 2.0 * kPi / n.quad_phi;
  return q;
}

// The traced rays of one table node (OrderSolver::trace_rays): rays [q][k], their nodes in one vector.
struct NodeRays {
  std::vector<TracedNode> nodes;
  std::vector<TracedRay> rays;
};

// One order's results at every node.
struct OrderResult {
  ScatteringTables field;  // moments and aerosol of L_n; sky_irradiance E_n [r][mu_s]
};

// Sum over nodes of m0 (the radiance integrated over the sphere): the size of an order, per wavelength.
FloatSpectrum total_m0(const ScatteringTables& t) {
  FloatSpectrum s(0.0f);
  for (const RadianceMoments& m : t.moments) s += m.m0;
  return s;
}

void add_scaled(ScatteringTables& to, const ScatteringTables& from, const FloatSpectrum& k) {
  auto add = [&](FloatSpectrum& a, const FloatSpectrum& b) { a += b * k; };
  if (to.moments.empty()) {
    to.moments.assign(from.moments.size(), RadianceMoments{});
    to.aerosol.assign(from.aerosol.size(), FloatSpectrum(0.0f));
    to.sky_irradiance.assign(from.sky_irradiance.size(), FloatSpectrum(0.0f));
  }
  for (std::size_t i = 0; i < from.moments.size(); ++i) {
    add(to.moments[i].m0, from.moments[i].m0);
    add(to.moments[i].xx, from.moments[i].xx);
    add(to.moments[i].yy, from.moments[i].yy);
    add(to.moments[i].zz, from.moments[i].zz);
    add(to.moments[i].xz, from.moments[i].xz);
  }
  // The aerosol table (38 MB at the default sizes) in parallel blocks: between two orders this is
  // the one pass over it that would otherwise run on one core. Element-wise, so the same bits.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, from.aerosol.size(), 4096), [&](const tbb::blocked_range<std::size_t>& b) {
    for (std::size_t i = b.begin(); i < b.end(); ++i) add(to.aerosol[i], from.aerosol[i]);
  });
  for (std::size_t i = 0; i < from.sky_irradiance.size(); ++i) add(to.sky_irradiance[i], from.sky_irradiance[i]);
}

// sum over q < nq, k < nk of kernel[q * q_stride + k] L[q * nk + k]: one outgoing direction's aerosol
// convolution (OrderSolver::solve), in this order.
SKYRENDER_SPECTRAL_CLONES
FloatSpectrum convolve(const float* kernel, std::size_t q_stride, const FloatSpectrum* L, int nq, int nk) {
  FloatSpectrum a(0.0f);
  for (int q = 0; q < nq; ++q) {
    const float* kk = kernel + static_cast<std::size_t>(q) * q_stride;
    const FloatSpectrum* lq = L + static_cast<std::size_t>(q) * nk;
    for (int k = 0; k < nk; ++k) a.add_scaled(lq[k], kk[k]);
  }
  return a;
}

// The incoming zenith quadrature and the aerosol kernels of every radius of the tables.
struct AerosolKernels {
  std::vector<ZenithQuadrature> quad;       // [r]
  std::vector<std::vector<float>> kernels;  // [r][o][q][l][k], below
  std::size_t bytes() const {
    std::size_t b = 0;
    for (const std::vector<float>& k : kernels) b += k.size() * sizeof(float);
    return b;
  }
};

// n: the tables' sizes (outputs); qn: the incoming quadrature's sizes (its quad_* fields);
// ground_crowding: the exponent of its ground segment (1 = Gauss-Legendre, zenith_quadrature).
AerosolKernels build_aerosol_kernels(const Atmosphere& atm, const TableGrid& grid, const TableSizes& n, const TableSizes& qn,
                                     double ground_crowding) {
  const int half = qn.quad_phi / 2;
  AerosolKernels out;
  out.quad.resize(n.r);
  out.kernels.resize(n.r);
  // One radius per task (each writes only its own quadrature and kernel): deterministic.
  tbb::parallel_for(0, n.r, [&](int i) {
    const double r = grid.r_at(i);
    const double mu_h = i == 0 ? 0.0 : -std::sqrt(std::max(0.0, 1.0 - std::pow(atm.ground_radius_m() / r, 2)));
    out.quad[i] = zenith_quadrature(qn, mu_h, ground_crowding);
    // Aerosol kernel per outgoing direction (zenith node o, azimuth node l), incoming zenith node q
    // and incoming azimuth pair +-phi_k (L is even in azimuth):
    //   K2[o][q][l][k] = integral of P(o . w) over the cells of (q, +phi_k) and (q, -phi_k),
    // a cell spanning its Gauss-Legendre weight in mu (the weights tile the segment) and 2 pi / N in
    // azimuth. Cells within 40 deg of o, where the Cornette-Shanks peak varies within a cell, are
    // integrated on 6 x 6 sub-samples, the others by their centre. The cells then hold P's integral
    // to within 2 % (full quadrature) or 10 % (the coarse one of orders >= 3), and what they miss is
    // put back in proportion below (measured at T = 10, order 2: renormalising or not, or 16 x 16
    // sub-samples everywhere, changes the sky radiance by < 0.3 %).
    const ZenithQuadrature& zq = out.quad[i];
    const int nq = static_cast<int>(zq.mu.size());
    const std::vector<double>& lo = zq.lo;
    const std::vector<double>& hi = zq.hi;
    const double dphi = 2.0 * kPi / qn.quad_phi;
    constexpr int kSub = 6;
    std::vector<float> k2(static_cast<std::size_t>(n.mu) * nq * n.phi * (half + 1));
    for (int o = 0; o < n.mu; ++o) {
      const double mo = grid.mu_at(o), so = std::sqrt(std::max(0.0, 1.0 - mo * mo));
      for (int l = 0; l < n.phi; ++l) {
        const double phi_o = grid.phi_at(l);
        for (int q = 0; q < nq; ++q) {
          for (int k = 0; k <= half; ++k) {
            double v = 0.0;
            for (int sign : {1, -1}) {
              if (sign < 0 && (k == 0 || k == half)) continue;
              const double phi_k = sign * dphi * k;
              const double sq = std::sqrt(std::max(0.0, 1.0 - zq.mu[q] * zq.mu[q]));
              const double c = mo * zq.mu[q] + so * sq * std::cos(phi_o - phi_k);
              if (c < std::cos(40.0 * kPi / 180.0)) {
                v += zq.w[q] * atm.aerosol_phase(c);
                continue;
              }
              // The sub-samples' azimuth cosines, once per cell rather than once per sub-sample.
              std::array<double, kSub> cos_sub;
              for (int b = 0; b < kSub; ++b) cos_sub[b] = std::cos(phi_o - (phi_k + dphi * ((b + 0.5) / kSub - 0.5)));
              for (int a = 0; a < kSub; ++a) {
                const double m = lo[q] + (hi[q] - lo[q]) * (a + 0.5) / kSub, sm = std::sqrt(std::max(0.0, 1.0 - m * m));
                for (int b = 0; b < kSub; ++b)
                  v += (hi[q] - lo[q]) * dphi / (kSub * kSub) * atm.aerosol_phase(mo * m + so * sm * cos_sub[b]);
              }
            }
            k2[((static_cast<std::size_t>(o) * nq + q) * n.phi + l) * (half + 1) + k] = static_cast<float>(v);
          }
        }
        // What the cells still miss is put back in proportion (see above).
        double norm = 0.0;
        for (int q = 0; q < nq; ++q)
          for (int k = 0; k <= half; ++k) norm += k2[((static_cast<std::size_t>(o) * nq + q) * n.phi + l) * (half + 1) + k];
        for (int q = 0; q < nq; ++q)
          for (int k = 0; k <= half; ++k)
            k2[((static_cast<std::size_t>(o) * nq + q) * n.phi + l) * (half + 1) + k] /= static_cast<float>(norm);
      }
    }
    out.kernels[i] = std::move(k2);
  });
  return out;
}

// build_aerosol_kernels() through a cache. Why: they depend on the geometry (radii), the table sizes
// and the aerosol's asymmetry g, not on the turbidity, and cost ~0.5 s of CPU per precomputation (its
// two solvers; T = 3: 9.58 s built, 9.07 s cached), so a bake's eight turbidities build them once. The key spells out every input;
// the entries (11 MB at the default sizes) stay for the process, the oldest dropped beyond
// kKernelCacheBytes. Built outside the lock (two solvers starting together may both build the same
// entry; the first stored is kept, and both are the same values): a thread never waits on another's
// build, whose tbb::parallel_for could otherwise steal a task that waits on the lock.
constexpr std::size_t kKernelCacheBytes = 64u << 20;

std::shared_ptr<const AerosolKernels> shared_aerosol_kernels(const Atmosphere& atm, const TableGrid& grid,
                                                             const TableSizes& n, const TableSizes& qn,
                                                             double ground_crowding) {
  struct Entry {
    std::string key;
    std::shared_ptr<const AerosolKernels> kernels;
  };
  static std::mutex mutex;
  static std::deque<Entry> cache;  // oldest first
  char key[256];
  std::snprintf(key, sizeof key, "Rg=%.17g Rt=%.17g g=%.17g crowding=%.17g r=%d mu=%d phi=%d quad=%d,%d,%d,%d",
                atm.ground_radius_m(), atm.top_radius_m(), atm.parameters().aerosol_g, ground_crowding, n.r, n.mu, n.phi,
                qn.quad_up, qn.quad_limb, qn.quad_down, qn.quad_phi);
  {
    const std::lock_guard lock(mutex);
    for (const Entry& e : cache)
      if (e.key == key) return e.kernels;
  }
  auto built = std::make_shared<const AerosolKernels>(build_aerosol_kernels(atm, grid, n, qn, ground_crowding));
  const std::lock_guard lock(mutex);
  for (const Entry& e : cache)
    if (e.key == key) return e.kernels;
  cache.push_back({key, built});
  std::size_t total = 0;
  for (const Entry& e : cache) total += e.kernels->bytes();
  while (cache.size() > 1 && total > kKernelCacheBytes) {
    total -= cache.front().kernels->bytes();
    cache.pop_front();
  }
  return built;
}

class OrderSolver {
 public:
  // n, qn, ground_crowding: as build_aerosol_kernels().
  OrderSolver(const Atmosphere& atm, const TableSizes& n, const TableSizes& qn, double ground_crowding)
      : atm_(atm),
        n_(n),
        qn_(qn),
        grid_(n, atm.ground_radius_m(), atm.top_radius_m()),
        rays_(atm, grid_, kInternalStepScale),
        g_(atm.parameters().aerosol_g),
        kernels_(shared_aerosol_kernels(atm, grid_, n, qn, ground_crowding)) {}

  // A node of the tables (radius index i = node / n_.mu_s, sun index node % n_.mu_s) and its
  // zenith quadrature, as both trace_rays() and solve() walk them.
  struct NodeGeometry {
    int i = 0, nq = 0;
    double r = 0.0, mu_s = 0.0, sin_s = 0.0;
    const ZenithQuadrature* zq = nullptr;
  };
  NodeGeometry node_geometry(std::size_t node) const {
    NodeGeometry g;
    g.i = static_cast<int>(node / n_.mu_s);
    g.r = grid_.r_at(g.i);
    g.mu_s = grid_.mu_s_at(static_cast<int>(node % n_.mu_s));
    g.sin_s = std::sqrt(std::max(0.0, 1.0 - g.mu_s * g.mu_s));
    g.zq = &kernels_->quad[g.i];
    g.nq = static_cast<int>(g.zq->mu.size());
    return g;
  }
  // The node's quadrature rays: every zenith direction q with a weight, and azimuths k in
  // [0, quad_phi / 2] (the other half mirrors them), with the sine of the zenith angle, the azimuth
  // phi from the sun and the cosine nu to the sun: f(q, k, mu, sin_theta, phi, nu).
  template <typename F>
  void for_each_ray(const NodeGeometry& g, F&& f) const {
    const int half = qn_.quad_phi / 2;
    for (int q = 0; q < g.nq; ++q) {
      if (g.zq->w[q] == 0.0) continue;
      const double mu = g.zq->mu[q], sq = std::sqrt(std::max(0.0, 1.0 - mu * mu));
      for (int k = 0; k <= half; ++k) {
        const double phi = 2.0 * kPi * k / qn_.quad_phi;
        f(q, k, mu, sq, phi, mu * g.mu_s + sq * g.sin_s * std::cos(phi));
      }
    }
  }

  // Every ray of every node traced once (RayIntegrator::trace), for solve() with sources without
  // single scattering: the orders >= 3 all march the same rays through the same atmosphere, and
  // re-reading the traced nodes leaves out the march, the columns and the table coordinates (about
  // 2/3 of a ray's work) from every order after the first, with the same bits.
  std::vector<NodeRays> trace_rays() const {
    const std::size_t nodes = static_cast<std::size_t>(n_.r) * n_.mu_s;
    std::vector<NodeRays> traced(nodes);
    const int half = qn_.quad_phi / 2;
    tbb::parallel_for(std::size_t{0}, nodes, [&](std::size_t node) {
      const NodeGeometry g = node_geometry(node);
      NodeRays& t = traced[node];
      t.rays.resize(static_cast<std::size_t>(g.nq) * (half + 1));
      for_each_ray(g, [&](int q, int k, double mu, double, double, double nu) {
        t.rays[static_cast<std::size_t>(q) * (half + 1) + k] = rays_.trace(g.r, mu, g.mu_s, nu, 1e30, true, t.nodes);
      });
      t.nodes.shrink_to_fit();
    });
    return traced;
  }

  // L_n at every node and quadrature direction from the given sources, reduced to the tables; with
  // `traced` (trace_rays(), sources without single scattering) the rays are read, not marched.
  ScatteringTables solve(const LightSources& sources, const std::vector<NodeRays>* traced = nullptr) const {
    ScatteringTables t;
    t.sizes = n_;
    const std::size_t nodes = static_cast<std::size_t>(n_.r) * n_.mu_s;
    t.moments.assign(nodes, RadianceMoments{});
    t.aerosol.assign(nodes * n_.mu * n_.phi, FloatSpectrum(0.0f));
    t.sky_irradiance.assign(nodes, FloatSpectrum(0.0f));
    const int half = qn_.quad_phi / 2;
    tbb::parallel_for(std::size_t{0}, nodes, [&](std::size_t node) {
      const NodeGeometry g = node_geometry(node);
      const int i = g.i, nq = g.nq;
      const double r = g.r, mu_s = g.mu_s, ss = g.sin_s;
      const ZenithQuadrature& zq = *g.zq;
      std::vector<FloatSpectrum> L(static_cast<std::size_t>(nq) * (half + 1), FloatSpectrum(0.0f));
      RadianceMoments m;
      FloatSpectrum e(0.0f);
      for_each_ray(g, [&](int q, int k, double mu, double sq, double phi, double nu) {
        const std::size_t ray = static_cast<std::size_t>(q) * (half + 1) + k;
        const FloatSpectrum l = traced ? rays_.read((*traced)[node].rays[ray], (*traced)[node].nodes, sources)
                                       : rays_.integrate(r, mu, mu_s, nu, 1e30, sources, true).inscatter;
        L[ray] = l;
        // The pair +-phi (once for 0 and pi): moments of w w^T L, the y-moments cancel.
        const float w = static_cast<float>(zq.w[q] * ((k == 0 || k == half) ? 1.0 : 2.0));
        const float cx = static_cast<float>(sq * std::cos(phi)), cy = static_cast<float>(sq * std::sin(phi)),
                    cz = static_cast<float>(mu);
        m.m0.add_scaled(l, w);
        m.xx.add_scaled(l, w * cx * cx);
        m.yy.add_scaled(l, w * cy * cy);
        m.zz.add_scaled(l, w * cz * cz);
        m.xz.add_scaled(l, w * cx * cz);
        if (mu > 0.0) e.add_scaled(l, w * cz);  // upward hemisphere: E = integral L mu dw
      });
      t.moments[node] = m;
      t.sky_irradiance[node] = e;
      // Aerosol convolution A_M[o][l] = sum_q sum_k K2[o][q][l][k] L[q][k], stored as A_M / S(nu_ol),
      // nu_ol the cosine of the angle between the node's outgoing direction and the sun (the view
      // rays interpolate what is stored, which must be smooth: scattering_tables.h).
      const std::vector<float>& k2 = kernels_->kernels[i];
      for (int o = 0; o < n_.mu; ++o) {
        const double mo = grid_.mu_at(o), so = std::sqrt(std::max(0.0, 1.0 - mo * mo));
        for (int l = 0; l < n_.phi; ++l) {
          const double nu_ol = mo * mu_s + so * ss * std::cos(grid_.phi_at(l));
          const FloatSpectrum a = convolve(&k2[(static_cast<std::size_t>(o) * nq * n_.phi + l) * (half + 1)],
                                           static_cast<std::size_t>(n_.phi) * (half + 1), L.data(), nq, half + 1);
          t.aerosol[(node * n_.mu + o) * n_.phi + l] = a * static_cast<float>(1.0 / aerosol_interpolation_shape(g_, nu_ol));
        }
      }
    });
    return t;
  }

  std::vector<FloatSpectrum> ground_row(const ScatteringTables& t) const {
    return {t.sky_irradiance.begin(), t.sky_irradiance.begin() + n_.mu_s};
  }

 private:
  const Atmosphere& atm_;
  TableSizes n_, qn_;
  TableGrid grid_;
  RayIntegrator rays_;
  double g_;  // the aerosol asymmetry, for the interpolation shape S
  std::shared_ptr<const AerosolKernels> kernels_;
};

}  // namespace

ScatteringTables precompute_scattering(const Atmosphere& atm, const TableSizes& sizes, int orders, ScatteringReport* report) {
  // Orders 1 and 2 (whose radiance still holds the sharp aureole of single scattering) use the
  // full incoming quadrature; from order 3 on the radiance is smooth and a quadrature with half the
  // nodes per dimension is used (measured at T = 10, sky radiance at the ground: the full one for
  // every order changes it by 0.2-0.5 %, toward the Monte Carlo, for 3.5 times the precomputation).
  const OrderSolver solver(atm, sizes, sizes, 1.0);
  TableSizes coarse = sizes;
  coarse.quad_up = std::max(2, sizes.quad_up / 2);
  coarse.quad_limb = std::max(1, sizes.quad_limb / 2);
  coarse.quad_down = std::max(2, sizes.quad_down * 2 / 3);  // 4 crowded nodes: see kGroundCrowding
  coarse.quad_phi = std::max(4, 2 * (sizes.quad_phi / 4));
  const OrderSolver smooth_solver(atm, sizes, coarse, kGroundCrowding);
  ScatteringTables total;  // fields of orders 1..K-1 (what view rays need), E of orders 1..K
  total.sizes = sizes;
  std::vector<FloatSpectrum> ground_sum(sizes.mu_s, FloatSpectrum(0.0f));
  const FloatSpectrum one(1.0f);

  LightSources first;
  first.single_scattering = true;
  first.ground_direct_sun = true;
  ScatteringTables prev = solver.solve(first);  // L_1
  FloatSpectrum prev_size = total_m0(prev);
  ScatteringTables sky;  // E of orders 1..n
  sky.sky_irradiance = prev.sky_irradiance;
  int n = 1;
  double tail_share = 0.0;
  const int max_orders = orders > 0 ? orders : kMaxOrders;
  std::vector<FloatSpectrum> ground_prev;
  std::vector<NodeRays> traced;
  while (n < max_orders) {
    // prev = L_n: its field feeds order n + 1.
    add_scaled(total, prev, one);
    ground_prev = solver.ground_row(prev);
    for (int j = 0; j < sizes.mu_s; ++j) ground_sum[j] += ground_prev[j];
    LightSources next;
    next.field = &prev;
    next.ground_sky = &ground_prev;
    // Orders >= 3: the coarse quadrature's rays, traced once before the first of them.
    if (n + 1 >= 3 && traced.empty()) traced = smooth_solver.trace_rays();
    ScatteringTables cur = n + 1 >= 3 ? smooth_solver.solve(next, &traced) : solver.solve(next);  // L_{n+1}
    ++n;
    for (std::size_t i = 0; i < cur.sky_irradiance.size(); ++i) sky.sky_irradiance[i] += cur.sky_irradiance[i];
    const FloatSpectrum size = total_m0(cur);
    prev = std::move(cur);
    if (orders == 0 && n >= 3) {
      // Geometric tail of the orders after n: L_n q / (1 - q), q = |L_n| / |L_{n-1}|.
      const FloatSpectrum sum_total = total_m0(total) + size;
      FloatSpectrum tail;
      double share = 0.0;
      for (std::size_t i = 0; i < kSpectrumSamples; ++i) {
        const float q = std::min(prev_size.v[i] > 0.0f ? size.v[i] / prev_size.v[i] : 0.0f, 0.95f);
        tail.v[i] = q / (1.0f - q);
        if (sum_total.v[i] > 0.0f) share = std::max(share, static_cast<double>(size.v[i] * tail.v[i] / sum_total.v[i]));
      }
      if (share < kTailTolerance || n == max_orders) {
        // Converged: the field of L_n and the tail estimate both feed the view rays.
        add_scaled(total, prev, one + tail);
        const std::vector<FloatSpectrum> g = solver.ground_row(prev);
        for (int j = 0; j < sizes.mu_s; ++j) ground_sum[j] += g[j] * (one + tail);
        for (std::size_t i = 0; i < prev.sky_irradiance.size(); ++i) sky.sky_irradiance[i] += prev.sky_irradiance[i] * tail;
        tail_share = share;
        break;
      }
    }
    prev_size = size;
  }
  total.orders = orders > 0 ? orders : 0;
  total.sky_irradiance = sky.sky_irradiance;
  total.ground_sky_irradiance = ground_sum;
  if (orders == 1) {
    // Single scattering only: no field for view rays, no sky light on the ground.
    total.moments.clear();
    total.aerosol.clear();
  }
  if (report) {
    report->orders_computed = n;
    report->tail_fraction = tail_share;
  }
  return total;
}

}  // namespace skyrender
