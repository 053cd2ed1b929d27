#pragma once
// The mathematical constants of the project, once. Angles in scenes and files are degrees; the
// code works in radians: x_rad = x_deg * kDegToRad.
namespace skyrender {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

}  // namespace skyrender
