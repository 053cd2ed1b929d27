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

  // The scattering density of the tabulated orders at a point, for a ray direction (used by the
  // integration; public for tests).
  FloatSpectrum multiple_scattering_density(const ScatteringTables& field, double r_m, double mu, double mu_s,
                                            double nu) const;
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
};

}  // namespace skyrender
