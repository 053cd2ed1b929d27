#pragma once
// ViewTable: one frame's answers for every view direction of one observer, so that per-pixel
// work is a table read. Built by the exact solver at each node, in RGB (the renderer's units):
//   * sky radiance L(theta, phi): the view zenith split at the geometric horizon into a sky part
//     and a ground part, each with its own nodes (interpolation never mixes sky and ground),
//     nodes denser towards the horizon; azimuth from the sun's, [0, pi] (the sky is symmetric);
//   * aerosol perspective: at each direction node the in-scatter and the optical depth (per RGB
//     channel) of the first d metres, at distances d = D (k / (N - 1))^2, D the length to where
//     the ray leaves the atmosphere (clipped at the ground).
// Rgb transmittance of a spectral transmittance T: channel-wise rgb(T E_sun) / rgb(E_sun), the
// transmittance of sunlit white (E_sun the extraterrestrial solar spectrum).
#include <vector>

#include <glm/vec3.hpp>

#include "core/common/rgb.h"
#include "core/sky/atmosphere_model.h"
#include "core/radiative/reference_solver.h"

namespace skyrender {

struct ViewTableSizes {
  int sky_zenith = 96;     // nodes from the zenith to the horizon
  int ground_zenith = 32;  // nodes from the horizon to the nadir
  int azimuth = 96;        // nodes over [0, pi]
  int distances = 32;      // nodes along each ray
};

// Rgb transmittance of sunlit white through a spectral transmittance (see the file comment).
Rgb rgb_transmittance(const Spectrum& transmittance);

class ViewTable {
 public:
  ViewTable(const ReferenceSolver& solver, double altitude_m, double sun_zenith_rad, const ViewTableSizes& sizes = {});

  // view: a unit vector in the observer's sun frame (atmosphere_model.h).
  Rgb sky_radiance(const glm::dvec3& view) const;
  SegmentLight segment(const glm::dvec3& view, double length_m) const;

 private:
  struct Node {
    Rgb radiance;
    float length_m = 0.0f;  // D
  };
  ViewTableSizes n_;
  double r_m_, mu_s_, mu_h_, theta_h_;
  std::vector<Node> nodes_;       // [zenith row][azimuth]; rows 0..sky-1 sky, then ground
  std::vector<Rgb> inscatter_;    // [row][azimuth][distance]
  std::vector<Rgb> depth_;        // -ln(rgb transmittance), same layout

  double zenith_of_row(int row) const;
  // Row (continuous, within the sky or the ground block) and azimuth index of a direction.
  void locate(const glm::dvec3& view, int& row0, float& frow, int& col0, float& fcol) const;
};

}  // namespace skyrender
