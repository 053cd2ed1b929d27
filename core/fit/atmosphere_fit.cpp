#include "core/fit/atmosphere_fit.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include <ceres/ceres.h>
#include <tbb/parallel_for.h>

#include "core/atmosphere/aerosol_amount.h"
#include "core/atmosphere/atmosphere.h"
#include "core/common/error.h"
#include "core/common/math_constants.h"
#include "core/common/stopwatch.h"
#include "core/common/text.h"
#include "core/radiative/reference_solver.h"
#include "core/spectral/color.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

// The wavelengths of the spectral residuals: 400, 450, ..., 700 nm (indices of the 48 samples).
constexpr std::size_t kFitBands[] = {4, 9, 14, 19, 24, 29, 34};
constexpr double kChromaticityWeight = 5.0;
constexpr double kCauchyScale = 0.1;
constexpr double kDifferenceStep = 0.02;  // of each parameter's range

double get(const AtmosphereParameters& a, FitParameter p) {
  switch (p) {
    case FitParameter::kAerosolOpticalDepth550: return aerosol_optical_depth_550(a);
    case FitParameter::kAngstromAlpha: return a.angstrom_alpha;
    case FitParameter::kAerosolSingleScatteringAlbedo: return a.aerosol_single_scattering_albedo;
    case FitParameter::kAerosolG: return a.aerosol_g;
    case FitParameter::kAerosolScaleHeight: return a.aerosol_scale_height_m;
    case FitParameter::kOzoneColumn: return a.ozone_column_du;
    case FitParameter::kGroundAlbedo: return a.ground_albedo;
  }
  return 0.0;
}

void set(AtmosphereParameters& a, FitParameter p, double v) {
  switch (p) {
    case FitParameter::kAerosolOpticalDepth550: a.turbidity = turbidity_for_aerosol_optical_depth_550(a, v); break;
    case FitParameter::kAngstromAlpha: a.angstrom_alpha = v; break;
    case FitParameter::kAerosolSingleScatteringAlbedo: a.aerosol_single_scattering_albedo = v; break;
    case FitParameter::kAerosolG: a.aerosol_g = v; break;
    case FitParameter::kAerosolScaleHeight: a.aerosol_scale_height_m = v; break;
    case FitParameter::kOzoneColumn: a.ozone_column_du = v; break;
    case FitParameter::kGroundAlbedo: a.ground_albedo = v; break;
  }
}

const FitParameterInfo& info(FitParameter p) {
  for (const FitParameterInfo& i : fit_parameters())
    if (i.parameter == p) return i;
  throw std::logic_error("fit parameter without info");
}

// The modelled sky at every sample for one atmosphere and table resolution.
class SkyEvaluator {
 public:
  SkyEvaluator(const std::vector<MeasuredSky>& skies, double altitude_m) : skies_(skies), altitude_m_(altitude_m) {
    for (std::size_t s = 0; s < skies.size(); ++s)
      for (const MeasuredSample& m : skies[s].samples) samples_.push_back({static_cast<int>(s), &m});
  }
  std::size_t sample_count() const { return samples_.size(); }
  bool spectral(std::size_t i) const { return samples_[i].sample->radiance.has_value(); }
  bool has_xy(std::size_t i) const { return samples_[i].sample->xy.has_value(); }

  // The spectra at every sample.
  std::vector<Spectrum> spectra(const AtmosphereParameters& a, double resolution_scale, const std::string& cache_dir) const {
    SolverSettings settings;
    settings.resolution_scale = resolution_scale;
    settings.cache_dir = cache_dir;
    const ReferenceSolver solver(Atmosphere(a), settings);
    const double r = a.ground_radius_m + altitude_m_;
    std::vector<Spectrum> out(samples_.size());
    // Each sample writes its own slot: the result does not depend on scheduling.
    tbb::parallel_for(std::size_t{0}, samples_.size(), [&](std::size_t i) {
      const MeasuredSample& m = *samples_[i].sample;
      const double th = m.view_zenith_deg * kDegToRad, ts = skies_[samples_[i].sky].sun_zenith_deg * kDegToRad;
      const double mu = std::cos(th), mu_s = std::cos(ts);
      const double nu = mu * mu_s + std::sin(th) * std::sin(ts) * std::cos(m.view_azimuth_deg * kDegToRad);
      out[i] = solver.sky_radiance(r, mu, mu_s, nu);
    });
    return out;
  }

  // The residuals (file comment) of given spectra, appended to `r`.
  void residuals(const std::vector<Spectrum>& L, std::vector<double>& r) const {
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      const MeasuredSample& m = *samples_[i].sample;
      if (m.radiance) {
        for (std::size_t b : kFitBands) r.push_back(std::log(std::max(L[i][b], 1e-30) / std::max((*m.radiance)[b], 1e-30)));
        continue;
      }
      const Xyz c = spectrum_to_xyz(L[i]);
      r.push_back(std::log(std::max(c.Y, 1e-30) / m.Y_cd_m2));
      if (m.xy) {
        const double sum = std::max(c.X + c.Y + c.Z, 1e-30);
        r.push_back(kChromaticityWeight * (c.X / sum - m.xy->x));
        r.push_back(kChromaticityWeight * (c.Y / sum - m.xy->y));
      }
    }
  }
  std::size_t residual_count() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < samples_.size(); ++i) n += spectral(i) ? std::size(kFitBands) : (has_xy(i) ? 3 : 1);
    return n;
  }

  std::vector<SampleResidual> sample_residuals(const std::vector<Spectrum>& L) const {
    std::vector<SampleResidual> out;
    for (std::size_t i = 0; i < samples_.size(); ++i) {
      const Xyz c = spectrum_to_xyz(L[i]);
      const double sum = std::max(c.X + c.Y + c.Z, 1e-30);
      out.push_back({samples_[i].sky, samples_[i].sample, c.Y, c.X / sum, c.Y / sum});
    }
    return out;
  }

 private:
  struct Entry {
    int sky;
    const MeasuredSample* sample;
  };
  const std::vector<MeasuredSky>& skies_;
  double altitude_m_;
  std::vector<Entry> samples_;
};

// Ceres cost over the free parameters, with forward differences (backward at an upper bound) of a
// fixed step, evaluations memoised by the parameter values.
class FitCost final : public ceres::CostFunction {
 public:
  FitCost(const SkyEvaluator& sky, const AtmosphereFitOptions& o, double resolution_scale, const std::string& cache_dir)
      : sky_(sky), o_(o), scale_(resolution_scale), cache_dir_(cache_dir) {
    mutable_parameter_block_sizes()->push_back(static_cast<int>(o.free.size()));
    set_num_residuals(static_cast<int>(sky.residual_count()));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const std::size_t k = o_.free.size(), n = static_cast<std::size_t>(num_residuals());
    std::vector<double> x(parameters[0], parameters[0] + k);
    const std::vector<double>& r0 = at(x);
    std::copy(r0.begin(), r0.end(), residuals);
    if (jacobians && jacobians[0]) {
      for (std::size_t j = 0; j < k; ++j) {
        const FitParameterInfo& in = info(o_.free[j]);
        double h = kDifferenceStep * (in.upper - in.lower);
        if (x[j] + h > in.upper) h = -h;
        std::vector<double> xh = x;
        xh[j] += h;
        const std::vector<double>& rh = at(xh);
        for (std::size_t i = 0; i < n; ++i) jacobians[0][i * k + j] = (rh[i] - r0[i]) / h;
      }
    }
    return true;
  }

  AtmosphereParameters atmosphere(const std::vector<double>& x) const {
    AtmosphereParameters a = o_.start;
    for (std::size_t j = 0; j < x.size(); ++j) set(a, o_.free[j], x[j]);
    return a;
  }
  int evaluations() const { return static_cast<int>(memo_.size()); }

 private:
  const SkyEvaluator& sky_;
  const AtmosphereFitOptions& o_;
  double scale_;
  std::string cache_dir_;
  mutable std::map<std::vector<double>, std::vector<double>> memo_;

  const std::vector<double>& at(const std::vector<double>& x) const {
    auto it = memo_.find(x);
    if (it != memo_.end()) return it->second;
    std::vector<double> r;
    sky_.residuals(sky_.spectra(atmosphere(x), scale_, cache_dir_), r);
    return memo_.emplace(x, std::move(r)).first->second;
  }
};

// Runs Ceres from x (in place) with the cost at one resolution; returns its brief report.
std::string solve(FitCost& cost, const AtmosphereFitOptions& o, std::vector<double>& x, int iterations) {
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // the caller keeps the cost (its evaluation count)
  ceres::Problem problem(po);
  problem.AddResidualBlock(&cost, new ceres::CauchyLoss(kCauchyScale), x.data());
  for (std::size_t j = 0; j < o.free.size(); ++j) {
    problem.SetParameterLowerBound(x.data(), static_cast<int>(j), info(o.free[j]).lower);
    problem.SetParameterUpperBound(x.data(), static_cast<int>(j), info(o.free[j]).upper);
  }
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = iterations;
  options.function_tolerance = 1e-5;
  options.parameter_tolerance = 1e-4;
  options.num_threads = 1;  // the evaluations are parallel inside
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return summary.BriefReport();
}

}  // namespace

const std::vector<FitParameterInfo>& fit_parameters() {
  // Bounds: physically meaningful and inside what the scene loader accepts.
  static const std::vector<FitParameterInfo> p = {
      {FitParameter::kAerosolOpticalDepth550, "aerosol_optical_depth_550", 0.005, 1.5},
      {FitParameter::kAngstromAlpha, "angstrom_alpha", 0.0, 2.5},
      {FitParameter::kAerosolSingleScatteringAlbedo, "aerosol_single_scattering_albedo", 0.5, 1.0},
      {FitParameter::kAerosolG, "aerosol_g", 0.3, 0.95},
      {FitParameter::kAerosolScaleHeight, "aerosol_scale_height_m", 300.0, 8000.0},
      {FitParameter::kOzoneColumn, "ozone_column_du", 200.0, 500.0},
      {FitParameter::kGroundAlbedo, "ground_albedo", 0.0, 0.6},
  };
  return p;
}

std::vector<FitParameter> default_free_parameters() {
  return {FitParameter::kAerosolOpticalDepth550, FitParameter::kAngstromAlpha, FitParameter::kAerosolSingleScatteringAlbedo,
          FitParameter::kAerosolG};
}

std::vector<FitParameter> parse_free_parameters(std::string_view list) {
  std::vector<FitParameter> out;
  std::string names;
  for (const FitParameterInfo& i : fit_parameters()) names += (names.empty() ? "" : ", ") + std::string(i.name);
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string_view item = list.substr(start, end - start);
    const FitParameterInfo* found = nullptr;
    for (const FitParameterInfo& i : fit_parameters())
      if (i.name == item) found = &i;
    if (!found) throw InputError("--free: '" + std::string(item) + "' is not a fitted parameter; expected a comma-separated list of " + names);
    if (std::find(out.begin(), out.end(), found->parameter) != out.end())
      throw InputError("--free: '" + std::string(item) + "' given twice");
    out.push_back(found->parameter);
    start = end + 1;
  }
  return out;
}

FitFigures fit_figures(const std::vector<SampleResidual>& residuals, int sky) {
  FitFigures f;
  double sum_model = 0.0, sum_measured = 0.0, best_zenith = 1e9;
  std::vector<const SampleResidual*> rs;
  for (const SampleResidual& r : residuals)
    if (sky < 0 || r.sky == sky) rs.push_back(&r);
  f.samples = static_cast<int>(rs.size());
  if (rs.empty()) return f;
  for (const SampleResidual* r : rs) {
    sum_model += r->Y_model_cd_m2;
    sum_measured += r->sample->Y_cd_m2;
    if (r->sample->view_zenith_deg < best_zenith) {
      best_zenith = r->sample->view_zenith_deg;
      f.zenith_ratio = r->Y_model_cd_m2 / r->sample->Y_cd_m2;
    }
  }
  const double scale = sum_model > 0.0 ? sum_measured / sum_model : 1.0;
  double abs_sq = 0.0, shape_sq = 0.0;
  std::vector<double> dxy;
  for (const SampleResidual* r : rs) {
    const double e = r->Y_model_cd_m2 / r->sample->Y_cd_m2 - 1.0, s = scale * r->Y_model_cd_m2 / r->sample->Y_cd_m2 - 1.0;
    abs_sq += e * e;
    shape_sq += s * s;
    if (r->sample->xy) dxy.push_back(std::hypot(r->x_model - r->sample->xy->x, r->y_model - r->sample->xy->y));
  }
  f.luminance_rms = std::sqrt(abs_sq / rs.size());
  f.shape_rms = std::sqrt(shape_sq / rs.size());
  if (!dxy.empty()) {
    std::sort(dxy.begin(), dxy.end());
    f.dxy_median = dxy.size() % 2 ? dxy[dxy.size() / 2] : 0.5 * (dxy[dxy.size() / 2 - 1] + dxy[dxy.size() / 2]);
  }
  return f;
}

std::vector<SampleResidual> evaluate_skies(const std::vector<MeasuredSky>& skies, double altitude_m, const AtmosphereParameters& atmosphere,
                                           double resolution_scale, const std::string& cache_dir) {
  const SkyEvaluator sky(skies, altitude_m);
  return sky.sample_residuals(sky.spectra(atmosphere, resolution_scale, cache_dir));
}

AtmosphereFitResult fit_atmosphere(const AtmosphereFitOptions& o) {
  if (o.skies.empty()) throw InputError("fit-atmosphere: no measured skies");
  if (o.free.empty()) throw InputError("--free: no parameter to fit");
  const SkyEvaluator sky(o.skies, o.altitude_m);
  std::vector<double> x;
  for (FitParameter p : o.free) {
    const FitParameterInfo& in = info(p);
    x.push_back(std::clamp(get(o.start, p), in.lower, in.upper));
  }
  AtmosphereFitResult result;

  // The search on cheap tables.
  Stopwatch search_clock;
  auto search = std::make_unique<FitCost>(sky, o, o.search_resolution_scale, "");
  result.search_summary = solve(*search, o, x, o.search_iterations);
  result.search_evaluations = search->evaluations();
  result.search_seconds = search_clock.elapsed_s();

  // The polish at full resolution; the last evaluation's tables stay in the cache.
  Stopwatch full_clock;
  auto full = std::make_unique<FitCost>(sky, o, o.full_resolution_scale, o.cache_dir);
  if (o.full_iterations > 0) result.full_summary = solve(*full, o, x, o.full_iterations);
  result.atmosphere = full->atmosphere(x);
  const std::vector<Spectrum> L_full = sky.spectra(result.atmosphere, o.full_resolution_scale, o.cache_dir);
  result.full_evaluations = full->evaluations();
  result.full_seconds = full_clock.elapsed_s();

  // How far the search's tables are from the full ones at the fitted atmosphere.
  const std::vector<Spectrum> L_search = sky.spectra(result.atmosphere, o.search_resolution_scale, "");
  double sq = 0.0;
  for (std::size_t i = 0; i < L_full.size(); ++i) {
    const double d = std::log(std::max(spectrum_to_xyz(L_search[i]).Y, 1e-30) / std::max(spectrum_to_xyz(L_full[i]).Y, 1e-30));
    sq += d * d;
  }
  result.search_vs_full_rms = std::sqrt(sq / std::max<std::size_t>(1, L_full.size()));

  result.residuals = sky.sample_residuals(L_full);
  for (std::size_t s = 0; s < o.skies.size(); ++s) result.per_sky.push_back(fit_figures(result.residuals, static_cast<int>(s)));
  result.all = fit_figures(result.residuals);
  return result;
}

}  // namespace skyrender
