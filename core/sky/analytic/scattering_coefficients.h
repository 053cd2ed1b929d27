#pragma once
// Sea-level scattering coefficients of air and haze as Preetham, Shirley & Smits 1999 (Appendix 3)
// give them and Hoffman & Preetham 2002 use them.
namespace skyrender {

// Rayleigh total scattering coefficient of air from its refractive index (m^-1):
//   beta_R = 8 pi^3 (n^2 - 1)^2 (6 + 3 p_n) / (3 N lambda^4 (6 - 7 p_n)),
// n = 1.0003 (refractive index of air), N = 2.545e25 m^-3 (molecular number density at sea level),
// p_n = 0.035 (depolarisation factor), lambda in m. 1.356e-5 m^-1 at 550 nm (the reference
// atmosphere's 1.359e-5 m^-1 from its own constant).
double rayleigh_beta_from_refractive_index_per_m(double lambda_nm);

// Mie total scattering coefficient of haze from turbidity T (m^-1):
//   beta_M = 0.434 c pi (2 pi / lambda)^(v - 2) K(lambda),  c = (0.6544 T - 0.6510) 1e-16,
// Junge exponent v = 4. Units: the printed formula is CGS (McCartney's, from which it comes): c in
// cm, lambda in cm, beta_M in cm^-1. Read in SI instead (lambda in m) it gives 0.0158 m^-1 at T = 3,
// a 250 m meteorological range, 100 times the haze of Preetham's own turbidity definition; the CGS
// reading gives 1.58e-4 m^-1, whose optical depth over a 1.2 km scale height (0.19) is the
// (T - 1) tau_R(550) = 0.22 that the definition T = (t_m + t_h) / t_m asks for. This is the reading
// used here; the ports instead scale the SI result by ad-hoc multipliers.
// c < 0 below T = 0.995; callers refuse T < 1.
double mie_beta_from_turbidity_per_m(double turbidity, double lambda_nm);

// K(lambda), the fudge factor of Preetham's Mie formula (0.67..0.69 in the visible). The values the
// Hoffman-Preetham ports print are 0.685, 0.679, 0.670 at 650, 570, 475 nm; K is interpolated
// linearly in lambda between them (and extrapolated linearly outside). RECONSTRUCTED: Preetham's own
// K table was not available.
double mie_k_factor(double lambda_nm);

}  // namespace skyrender
