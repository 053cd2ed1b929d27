#pragma once
// fit-atmosphere (docs/spec/cli.md): one atmosphere of the reference solver fitted, with Ceres, to
// one or more measured skies of the same site (core/measured/measured_sky.h) together.
//
// Residuals, per sample: where the file has spectra, r = ln(L_model / L_measured) at seven
// wavelengths (400, 450, ..., 700 nm), which carry the luminance and the colour (the Angstrom
// exponent is seen in the colour); otherwise r = ln(Y_model / Y_measured) and, with x,y,
// 5 (x_model - x_measured) and 5 (y_model - y_measured) (0.01 in x or y weighs as 5 % in Y). Loss:
// Cauchy with scale 0.1 (errors beyond ~10 % count less and less: the aureole, a cloud, a bad
// sample). Bounds on every free parameter (FitParameterInfo).
//
// Cost and its design: each evaluation builds a ReferenceSolver (the multiple-scattering tables of
// the trial atmosphere, seconds at full resolution). The search runs on cheaper tables
// (`search_resolution_scale`, 0.5: every table axis and quadrature halved), with forward
// differences of a 2 % step (the solver's answers are smooth on that scale, not on 1e-6: its ray
// steps move with the extinction); the residuals are then those of the full-resolution tables at
// the result (kept in the cache for the commands that use the fitted atmosphere), optionally after
// `full_iterations` more iterations at full resolution. The report says how far the search
// setting's sky is from the full one's at the fitted atmosphere: 0.24 % RMS in luminance on the
// four shared scans, so the default does no full-resolution iteration (on the shared scans two of
// them took 15 full evaluations, 5 times the search's time, and changed the figures by less than
// that).
#include <string>
#include <string_view>
#include <vector>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/measured/measured_sky.h"

namespace skyrender {

enum class FitParameter {
  kAerosolOpticalDepth550,
  kAngstromAlpha,
  kAerosolSingleScatteringAlbedo,
  kAerosolG,
  kAerosolScaleHeight,
  kOzoneColumn,
  kGroundAlbedo,
};

struct FitParameterInfo {
  FitParameter parameter;
  std::string_view name;  // the atmosphere key (--free LIST)
  double lower, upper;    // bounds of the fit
};
const std::vector<FitParameterInfo>& fit_parameters();
// "aerosol_optical_depth_550,angstrom_alpha,..." -> parameters; InputError naming the bad one.
std::vector<FitParameter> parse_free_parameters(std::string_view list);
// The default --free: optical depth at 550 nm, alpha, albedo, g.
std::vector<FitParameter> default_free_parameters();

struct AtmosphereFitOptions {
  std::vector<MeasuredSky> skies;      // each already without the sun's neighbourhood
  double altitude_m = 0.0;             // of the observer, above the ground sphere
  AtmosphereParameters start;          // the fixed keys and the free ones' first guess
  std::vector<FitParameter> free = default_free_parameters();
  double search_resolution_scale = 0.5;
  int search_iterations = 25;
  int full_iterations = 0;
  double full_resolution_scale = 1.0;  // the solver's own setting; tests use cheaper tables
  std::string cache_dir;               // for the full-resolution tables ("" none)
};

struct SampleResidual {
  int sky = 0;                          // index into options.skies
  const MeasuredSample* sample = nullptr;
  double Y_model_cd_m2 = 0.0;
  double x_model = 0.0, y_model = 0.0;
};

// Figures of one sky (or of all: sky = -1) at the fitted atmosphere.
struct FitFigures {
  int samples = 0;
  double luminance_rms = 0.0;  // RMS of Y_model / Y_measured - 1
  double shape_rms = 0.0;      // the same with the model scaled to the measured mean luminance
  double dxy_median = -1.0;    // median |(x, y)_model - (x, y)_measured|; < 0 without chromaticity
  double zenith_ratio = 0.0;   // Y_model / Y_measured of the sample nearest the zenith
};

struct AtmosphereFitResult {
  AtmosphereParameters atmosphere;
  std::vector<SampleResidual> residuals;  // at full resolution
  std::vector<FitFigures> per_sky;
  FitFigures all;
  int search_evaluations = 0, full_evaluations = 0;
  double search_seconds = 0.0, full_seconds = 0.0;
  double search_vs_full_rms = 0.0;  // RMS of ln(Y_search / Y_full) over the samples at the fitted atmosphere
  std::string search_summary, full_summary;  // Ceres' one-line reports
};

AtmosphereFitResult fit_atmosphere(const AtmosphereFitOptions& options);

// The model's luminance and chromaticity at every sample of `skies` for one atmosphere (solver
// tables at `resolution_scale`, read from and stored in `cache_dir` when not empty): how a fitted
// atmosphere predicts other scans.
std::vector<SampleResidual> evaluate_skies(const std::vector<MeasuredSky>& skies, double altitude_m, const AtmosphereParameters& atmosphere,
                                           double resolution_scale, const std::string& cache_dir);

// The figures of given samples (Y, xy from the model; the measured ones from each sample).
FitFigures fit_figures(const std::vector<SampleResidual>& residuals, int sky = -1);

}  // namespace skyrender
