#pragma once
// RayIntegrator: the radiative-transfer integral along one straight view ray in the spherical
// atmosphere,
//   L = integral_0^d T(0, t) J(t) dt  +  [ray ends on the ground] T(0, d) (albedo / pi) E_ground,
// J the scattering density (W m^-3 sr^-1 nm^-1): single scattering of sunlight and, from the
// tables, the orders >= 2.
//
// The ray is cut at its perigee, at the edges of the Earth's shadow (the sun below the local
// geometric horizon: no sunlight there, exactly) and at the kinks of the ozone tent; each piece
// into intervals no taller than 600 m + 0.3 z and no longer than one mean free path at the
// bluest wavelength (so the transmittance changes by at most a factor e). Each interval is
// integrated by Simpson's rule, the view transmittance at its three nodes coming from the exact
// columns (2-point Gauss-Legendre on each half). The march stops when the transmittance of every
// wavelength is below 1e-6 (what lies behind is then invisible).
#include <cstdint>
#include <functional>
#include <vector>

#include "core/atmosphere/atmosphere.h"
#include "core/radiative/float_spectrum.h"
#include "core/radiative/scattering_tables.h"

namespace skyrender {

// What lights the ray.
struct LightSources {
  bool single_scattering = false;           // sunlight scattered once
  const ScatteringTables* field = nullptr;  // scattering density of the orders the tables hold
  bool ground_direct_sun = false;           // the ground lit by the sun (for reflection)
  const std::vector<FloatSpectrum>* ground_sky = nullptr;  // sky irradiance of the ground [mu_s]
};

struct RayAnswer {
  FloatSpectrum inscatter{0.0f};     // radiance (W m^-2 sr^-1 nm^-1), incl. the ground if asked
  FloatSpectrum transmittance{1.0f};  // over the integrated length
  double length_m = 0.0;              // the integrated length (clipped at the ground)
  bool ends_on_ground = false;
};

// Where the scattering density of the tabulated orders is read at one point of a ray: the lower
// corner of its table cell, the interpolation fractions, the outgoing direction's weights of the
// Rayleigh moments (o_x^2, o_y^2, mu^2, 2 o_x mu, scattering_tables.h) and the two density
// profiles there. It depends on the geometry only, not on the tables' values: why it is split from
// the read itself, so that a ray traced once can be re-read with every order's tables.
struct DensityLookup {
  std::uint32_t moments = 0;  // [r][mu_s] index of the cell's lower corner
  std::uint32_t aerosol = 0;  // [r][mu_s][mu][phi] index of the cell's lower corner
  float f_r = 0, f_mu_s = 0, f_mu = 0, f_phi = 0;  // fractions along each axis
  float cxx = 0, cyy = 0, czz = 0, cxz = 0;        // Rayleigh moment weights of the direction
  float molecular = 0;                              // n_R(z) / n_R(0)
  float aerosol_shaped = 0;                         // n_a(z) / n_a(0) times S(nu) (A_M is stored over S)
};

// One node of a traced ray: its density lookup, the columns from the ray's start (float, as the
// transmittance uses them) and, on the middle node of each interval, the interval's Simpson weight
// h / 6 (m).
struct TracedNode {
  DensityLookup at;
  float molecular_m = 0, aerosol_m = 0, ozone_m = 0;
  float h6_m = 0;
};

// A ray traced for light sources without single scattering (the orders >= 2): the nodes of its
// march, node 0 at the start then (middle, end) per interval, exactly those integrate() visits.
// The nodes live in a shared vector (one per table node of the precomputation, fewer allocations).
struct TracedRay {
  std::uint32_t first = 0, count = 0;  // nodes [first, first + count) of the shared vector
  bool stopped = false;                // the march stopped where the ray became opaque
  bool adds_ground = false;            // ends on the ground and the ground's radiance is asked for
  double mu_s_ground = 0.0;            // the sun's cosine where the ray meets the ground
};

// Called after every interval: distance from the start (m), in-scatter so far, columns so far.
using RayStepObserver = std::function<void(double t_m, const FloatSpectrum& inscatter, const OpticalColumns& columns)>;

class RayIntegrator {
 public:
  // step_scale scales the intervals (the precomputation's own rays use kInternalStepScale, 0.5).
  RayIntegrator(const Atmosphere& atmosphere, const TableGrid& grid, double step_scale = 1.0);

  // The ray from radius r (mu = cos view zenith), the sun at mu_s, nu = cos(view, sun); the first
  // length_m metres (clipped at the ground; pass a huge value for the whole ray). With
  // include_ground, a ray that ends on the ground adds the ground's reflected radiance. `stops`
  // (optional) are distances where an interval must end, so the observer sees them exactly.
  RayAnswer integrate(double r_m, double mu, double mu_s, double nu, double length_m, const LightSources& sources,
                      bool include_ground, const RayStepObserver* observer = nullptr,
                      const std::vector<double>* stops = nullptr) const;

  // integrate() for light sources without single scattering, in two halves: trace() marches the
  // ray once and appends its nodes (geometry, columns, density lookups) to `nodes`; read() then
  // integrates the traced ray with any such sources (tables, ground irradiance). read(trace(...))
  // gives the same bits as integrate() (tested): the precomputation traces its rays of orders >= 3
  // once and reads them with each order's tables.
  TracedRay trace(double r_m, double mu, double mu_s, double nu, double length_m, bool include_ground,
                  std::vector<TracedNode>& nodes) const;
  FloatSpectrum read(const TracedRay& ray, const std::vector<TracedNode>& nodes, const LightSources& sources) const;

  // The scattering density of the tabulated orders at a point, for a ray direction (used by the
  // integration; public for tests).
  FloatSpectrum multiple_scattering_density(const ScatteringTables& field, double r_m, double mu, double mu_s,
                                            double nu) const;
  // The same in two halves: where to read (shape = S(nu) as a float, constant along a ray), and the read.
  DensityLookup density_lookup(double r_m, double mu, double mu_s, double nu, float shape) const;
  FloatSpectrum scattering_density(const ScatteringTables& field, const DensityLookup& at) const;
  // S(nu) of scattering_tables.h for this atmosphere's asymmetry, as the lookups use it.
  float interpolation_shape(double nu) const;
  // Irradiance of the ground (W m^-2 nm^-1) where the sun's cosine is mu_s_ground.
  FloatSpectrum ground_irradiance(double mu_s_ground, const LightSources& sources) const;
  // Direct irradiance of the sun through the atmosphere on a surface normal to it at (r, mu_s).
  FloatSpectrum sun_irradiance(double r_m, double mu_s) const;

  const Atmosphere& atmosphere() const { return atm_; }
  const TableGrid& grid() const { return grid_; }

 private:
  const Atmosphere& atm_;
  const TableGrid& grid_;
  double step_scale_;
  double Rg_, Rt_;
  FloatSpectrum beta_r_, beta_a_ext_, beta_a_sca_, sigma_o3_, sun_;
  double sigma_r_max_, sigma_a_max_, sigma_o3_max_;  // the largest over wavelength, m^-1

  FloatSpectrum optical_depth(const OpticalColumns& c) const;
  FloatSpectrum optical_depth_f(float molecular_m, float aerosol_m, float ozone_m) const;

  // The clamped geometry of one ray and the distances where its intervals must end.
  struct RaySetup {
    double r, mu, mu_s, nu, d;  // clamped inputs; d the integrated length
    double t_p, p2;             // perigee distance and squared perigee radius: radius^2 = (t - t_p)^2 + p2
    double sh0 = 1.0, sh1 = -1.0;  // the Earth's shadow along the ray (empty when sh0 >= sh1)
    bool ends_on_ground = false;
    bool empty = false;  // nothing to integrate (zero length, no ground asked for)
    std::vector<double> breaks;
    double radius_at(double t) const;
    bool lit(double t) const { return !(sh0 < sh1 && t > sh0 && t < sh1); }
  };
  RaySetup setup(double r, double mu, double mu_s, double nu, double length_m, bool with_shadow, bool include_ground,
                 const std::vector<double>* stops) const;
  // The march over the setup's pieces: calls step(t_a, t_m, t_b, col_m, col_b, lit) for every
  // interval, which returns true when the ray has become opaque (then the march stops). Returns
  // whether it stopped.
  template <class Step>
  bool march(const RaySetup& s, Step&& step) const;
  OpticalColumns columns_between(const RaySetup& s, double a, double b) const;
};

}  // namespace skyrender
