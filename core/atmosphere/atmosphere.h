#pragma once
// Atmosphere: the reference atmosphere of docs/spec/reference-atmosphere.md (and its variants), as spectral
// coefficients at an altitude, phase functions, and optical depth / transmittance along straight
// rays in the spherical shell R_g <= r <= R_t.
//
// Geometry of a ray: it starts at radius r_m with mu = cos(zenith angle); the radius at distance d
// is sqrt(d^2 + 2 r mu d + r^2). Altitude z = r - R_g.
//
// Accuracy: optical_depth() is a composite 8-point Gauss-Legendre quadrature split at the ray's
// perigee and at every kink of the density profiles, with sub-intervals no taller than 0.75 of the
// smallest scale height: its relative error is below 1e-9 (tests compare it with an independent
// fine trapezoid rule). transmittance_to_top() reads a table of columns (OpticalColumnTable); its
// error is measured by the tests and stated in docs/reference-solver.md.
#include <memory>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/atmosphere/molecular_density.h"
#include "core/atmosphere/optical_column_table.h"
#include "core/atmosphere/optical_columns.h"
#include "core/spectral/spectrum.h"

namespace skyrender {

class Atmosphere {
 public:
  // Throws InputError when a parameter is out of range (turbidity < 1, non-positive heights, ...).
  explicit Atmosphere(const AtmosphereParameters& parameters);

  const AtmosphereParameters& parameters() const { return p_; }
  double turbidity() const { return p_.turbidity; }
  double ground_radius_m() const { return p_.ground_radius_m; }
  double top_radius_m() const { return p_.top_radius_m; }

  // The same atmosphere with another turbidity. Cheap: shares the table of columns, which does not
  // depend on turbidity.
  Atmosphere with_turbidity(double turbidity) const;

  // Relative densities (1 at the reference altitude of each constituent).
  double molecular_density(double z_m) const { return molecular_(z_m); }
  double aerosol_density(double z_m) const;
  double ozone_density(double z_m) const { return ozone_tent(z_m); }

  // Spectral coefficients at altitude z (m^-1).
  Spectrum rayleigh_scattering(double z_m) const { return rayleigh_ground_ * molecular_density(z_m); }
  Spectrum aerosol_extinction(double z_m) const { return aerosol_ext_ground_ * aerosol_density(z_m); }
  Spectrum aerosol_scattering(double z_m) const { return aerosol_extinction(z_m) * p_.aerosol_single_scattering_albedo; }
  Spectrum ozone_absorption(double z_m) const { return ozone_abs_peak_ * ozone_density(z_m); }
  Spectrum extinction(double z_m) const;

  // The coefficients at the reference altitudes: multiply by the relative densities.
  const Spectrum& rayleigh_scattering_ground() const { return rayleigh_ground_; }
  const Spectrum& aerosol_extinction_ground() const { return aerosol_ext_ground_; }
  const Spectrum& ozone_absorption_peak() const { return ozone_abs_peak_; }
  double aerosol_single_scattering_albedo() const { return p_.aerosol_single_scattering_albedo; }

  // Vertical optical depth of the aerosols at 550 nm, (T - 1) * tau_R(550) (spec, eq. 2.8).
  double aerosol_optical_depth_550() const { return aerosol_tau_550_; }

  // Phase functions (sr^-1), cos_theta the cosine of the scattering angle:
  //   Rayleigh  3 / (16 pi) (1 + cos^2);
  //   Cornette-Shanks  3 / (8 pi) (1 - g^2) / (2 + g^2) (1 + cos^2) / (1 + g^2 - 2 g cos)^1.5.
  static double rayleigh_phase(double cos_theta);
  double aerosol_phase(double cos_theta) const;

  // Geometry with this atmosphere's radii.
  bool ray_hits_ground(double r_m, double mu) const;
  double distance_to_ground_m(double r_m, double mu) const;  // < 0 when the ray misses the ground
  double distance_to_top_m(double r_m, double mu) const;
  // Distance to where the ray leaves the atmosphere: the ground if it hits it, else the top.
  double distance_to_boundary_m(double r_m, double mu) const;

  // Columns along the first d metres of the ray (exact quadrature, see the file comment).
  OpticalColumns columns(double r_m, double mu, double d_m) const;
  // tau(lambda) of given columns (see optical_columns.h).
  Spectrum optical_depth(const OpticalColumns& c) const;
  Spectrum optical_depth(double r_m, double mu, double d_m) const { return optical_depth(columns(r_m, mu, d_m)); }
  Spectrum transmittance(double r_m, double mu, double d_m) const { return exp(optical_depth(r_m, mu, d_m) * -1.0); }

  // Transmittance from radius r along mu to the top of the atmosphere; 0 when the ray hits the
  // ground. Reads the table of columns (bilinear).
  Spectrum transmittance_to_top(double r_m, double mu) const;
  const OpticalColumnTable& column_table() const { return *table_; }

 private:
  AtmosphereParameters p_;
  MolecularDensity molecular_;
  Spectrum rayleigh_ground_, aerosol_ext_ground_, ozone_abs_peak_;
  double aerosol_tau_550_ = 0.0;
  std::shared_ptr<const OpticalColumnTable> table_;

  void set_aerosols();
};

}  // namespace skyrender
