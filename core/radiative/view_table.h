#pragma once
// ViewTable: one frame's answers for every view direction of one observer, so that per-pixel
// work is a table read. Built by the exact solver at each node, in RGB (the renderer's units):
//   * sky radiance L(theta, phi): the view zenith split at the geometric horizon into a sky part
//     and a ground part, each with its own nodes (interpolation never mixes sky and ground),
//     nodes denser towards the horizon; azimuth from the sun's, [0, pi] (the sky is symmetric);
//   * aerosol perspective: at each direction node the in-scatter and the optical depth (per RGB
//     channel) of the first d metres, at distances d = D (k / (N - 1))^2, D the length to where
//     the ray leaves the atmosphere (clipped at the ground).
// Rgb transmittance of a spectral transmittance T: rgb_transmittance (rgb_collapse.h), the
// transmittance of sunlit white.
//
// A node's two parts, its radiance (one ray march to the ground or the top, the exact answer of
// the solver there) and its N distances (one march with a break at each distance, no ground), are
// each computed the first time a look-up reads them (core/common/once_each.h): sky_radiance()
// reads the first, segment() the second. Why: a frame reads the directions its camera sees, a
// fifth or less of the sphere, the sky's directions mostly without the terrain's; a flight whose
// altitude or sun changes every frame needs a new table every frame; and a radiance alone costs a
// quarter of a node with its distances. The parts are pure functions of the observer and their
// index, so the values are the same bits as a table filled at once, whatever reads first.
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "core/common/once_each.h"
#include "core/common/rgb.h"
#include "core/radiative/float_spectrum.h"
#include "core/radiative/reference_solver.h"
#include "core/radiative/rgb_collapse.h"
#include "core/sky/atmosphere_model.h"

namespace skyrender {

struct ViewTableSizes {
  int sky_zenith = 96;     // nodes from the zenith to the horizon
  int ground_zenith = 32;  // nodes from the horizon to the nadir
  int azimuth = 96;        // nodes over [0, pi]
  int distances = 32;      // nodes along each ray
};

class ViewTable {
 public:
  ViewTable(const ReferenceSolver& solver, double altitude_m, double sun_zenith_rad, const ViewTableSizes& sizes = {});

  // A new observer: every node is forgotten (computed again when read); the memory is kept.
  // Not concurrent with the look-ups.
  void move_observer(double altitude_m, double sun_zenith_rad);
  // Every node's both parts now, in parallel (what the look-ups would compute one by one).
  void fill() const;
  // Parts computed since the observer was set (radiances, distance sets), and the node count.
  std::size_t radiances_computed() const { return radiance_ready_.ready_count(); }
  std::size_t distance_sets_computed() const { return distances_ready_.ready_count(); }
  std::size_t node_count() const { return nodes_.size(); }

  // view: a unit vector in the observer's sun frame (atmosphere_model.h). Thread-safe.
  Rgb sky_radiance(const glm::dvec3& view) const;
  SegmentLight segment(const glm::dvec3& view, double length_m) const;

 private:
  struct Node {
    Rgb radiance;           // the radiance part
    float length_m = 0.0f;  // D (the distances part)
  };
  const ReferenceSolver& solver_;
  ViewTableSizes n_;
  FloatSpectrum rayleigh_, aerosol_extinction_, ozone_;  // per metre of column (Atmosphere's, in float)
  double r_m_ = 0, mu_s_ = 1, sin_s_ = 0, mu_h_ = 0, theta_h_ = 0;
  OnceEach radiance_ready_, distances_ready_;  // which parts hold values for this observer
  mutable std::vector<Node> nodes_;      // [zenith row][azimuth]; rows 0..sky-1 sky, then ground
  mutable std::vector<Rgb> inscatter_;   // [row][azimuth][distance]
  mutable std::vector<Rgb> depth_;       // -ln(rgb transmittance), same layout

  double zenith_of_row(int row) const;
  // Row (continuous, within the sky or the ground block) and azimuth index of a direction.
  void locate(const glm::dvec3& view, int& row0, float& frow, int& col0, float& fcol) const;
  // The view cosine mu and the cosine to the sun nu of node idx.
  void node_direction(std::size_t idx, double& mu, double& nu) const;
  // Node (row, col)'s index, its radiance / distances computed first if they are not yet.
  std::size_t with_radiance(int row, int col) const;
  std::size_t with_distances(int row, int col) const;
  void compute_radiance(std::size_t idx) const;
  void compute_distances(std::size_t idx) const;
  // The Rgb in-scatter and optical depth of distance node `di` of node idx.
  void store(std::size_t idx, int di, const FloatSpectrum& inscatter, const OpticalColumns& columns) const;
};

}  // namespace skyrender
