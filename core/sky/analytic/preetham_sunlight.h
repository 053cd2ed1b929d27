#pragma once
// The sun's spectral transmittance through the whole atmosphere to a ground observer, after
// Preetham, Shirley & Smits 1999, Appendix 1 (itself after Iqbal 1983), with Kasten's air mass.
// Used by the Hoffman & Preetham and Preetham models for the sun colour, and (scaled to the
// observer's altitude) by Nielsen.
namespace skyrender {

// Kasten's relative optical air mass (dimensionless):
//   m = 1 / (cos theta_s + 0.15 (93.885 - theta_s_deg)^-1.253).
// 1 at the zenith, 36.5 at the horizon; the formula is defined up to theta_s = 93.885 deg and the
// argument is clamped to [0, 90] deg here (the models give no direct sun below their horizon).
double kasten_air_mass(double sun_zenith_rad);

// Vertical (air mass 1) optical depths of Appendix 1 at one wavelength:
//   Rayleigh  tau_R = 0.008735 lambda_um^-4.08,
//   aerosol   tau_a = beta lambda_um^-alpha, beta = 0.04608 T - 0.04586, alpha = 1.3,
//   ozone     tau_o = k_o(lambda) l, l = 0.35 cm.
// k_o (cm^-1): Appendix 1 tabulates it (Iqbal); here it is the project's ozone cross-section
// (core/spectral, Serdyuchenko 233 K) times Loschmidt's number 2.687e19 cm^-3 (the definition of a
// cm of ozone at STP) -- a substitution of the same physical quantity (0.135 vs Iqbal's 0.125 cm^-1
// at 600 nm). Mixed gases (k_g, only in the 760 nm O2 band) and water vapour (k_wa, from 690 nm up)
// are zero at the 680/550/440 nm RGB wavelengths in Iqbal's tables, so those factors are 1 there;
// they are not modelled at other wavelengths.
struct SunVerticalDepths {
  double rayleigh = 0.0;
  double aerosol = 0.0;
  double ozone = 0.0;
};
SunVerticalDepths preetham_sun_vertical_depths(double turbidity, double lambda_nm);

// The product of Appendix 1's transmittances for a ground observer:
//   tau_sun(lambda) = exp(-m (tau_R + tau_a + tau_o)),
// or 0 when the sun is below the horizontal (theta_s > 90 deg): no twilight in these models.
double preetham_sun_transmittance(double turbidity, double sun_zenith_rad, double lambda_nm);

}  // namespace skyrender
