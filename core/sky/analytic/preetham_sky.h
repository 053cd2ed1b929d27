#pragma once
// The sky of Preetham, Shirley & Smits 1999: the Perez et al. 1993 luminance-distribution function
// fitted, for Y and for the chromaticities x and y, with coefficients linear in turbidity T, and
// normalised by the zenith values of the paper's formulas:
//   V(theta, gamma) = V_zenith * F(theta, gamma) / F(0, theta_s),
//   F(theta, gamma) = (1 + A exp(B / cos theta)) (1 + C exp(D gamma) + E cos^2 gamma),
// theta the view zenith angle, gamma the angle between the view and the sun (both rad).
namespace skyrender {

struct PerezCoefficients {
  double A = 0.0, B = 0.0, C = 0.0, D = 0.0, E = 0.0;
};

struct PreethamPerez {
  PerezCoefficients Y, x, y;
};

// The paper's Table (as "A_Y = 0.1787 T - 1.4630", ...), linear in T.
PreethamPerez preetham_perez_coefficients(double turbidity);

// F(theta, gamma) given cos(theta), gamma and cos(gamma) (the caller has the cosine already, from a
// dot product; passing it saves a cos per call). cos(theta) is clamped to >= 1e-4: B / cos(theta)
// at and below the horizontal is -inf or +inf (the form is undefined there), so the horizon value
// is held (with B < 0, exp(B / 1e-4) = 0, the exact limit at the horizon).
double perez_F(const PerezCoefficients& k, double cos_theta, double gamma_rad, double cos_gamma);

// Zenith luminance (kcd m^-2) of the paper:
//   Y_z = (4.0453 T - 4.9710) tan(chi) - 0.2155 T + 2.4192,  chi = (4/9 - T/120)(pi - 2 theta_s).
double preetham_zenith_luminance_kcd_m2(double turbidity, double sun_zenith_rad);

// Zenith chromaticity of the paper: x_z = [T^2 T 1] M_x [theta_s^3 theta_s^2 theta_s 1]^T and
// likewise y_z, theta_s in rad, with the paper's 3x4 matrices.
double preetham_zenith_x(double turbidity, double sun_zenith_rad);
double preetham_zenith_y(double turbidity, double sun_zenith_rad);

}  // namespace skyrender
