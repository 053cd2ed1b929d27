#include "core/bake/perez_fit.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <ceres/ceres.h>

namespace skyrender {
namespace {

// All residuals of one map in one cost function, with the analytic Jacobian (about ten times
// faster than one auto-differentiated block per direction), in the parameters q = (s, b, C, D, E):
//   V = V_z R(u) I(gamma) / I(theta_s),  R = 1 + s h(b, u),  I(g) = 1 + C e^(D g) + E cos^2 g,
//   dV/ds = V h / R,               dV/db = V s h_b / R,  h_b = (u e^(-b u) - h) / b (-> -u^2/2),
//   dV/dC = V (e^(D gamma) / I(gamma) - e^(D theta_s) / I(theta_s)),
//   dV/dD = V C (gamma e^(D gamma) / I(gamma) - theta_s e^(D theta_s) / I(theta_s)),
//   dV/dE = V (cos^2 gamma / I(gamma) - cos^2 theta_s / I(theta_s)),
// and the residual is r = (V - V_sim) / scale, scale = V_sim (relative) or 1 (absolute).
class PerezMapCost final : public ceres::CostFunction {
 public:
  explicit PerezMapCost(const PerezFitProblem& p) : p_(p) {
    const bool relative = p.residual == PerezResidual::kRelative;
    for (const PerezSample& s : p.samples) {
      if (relative && !(s.value > 0.0)) continue;  // a black direction has no relative error
      const double u = std::max(0.0, 1.0 / s.gradation_cosine - 1.0 / p.zenith_gradation_cosine);
      rows_.push_back({u, s.gamma_rad, std::cos(s.gamma_rad) * std::cos(s.gamma_rad), s.value,
                       relative ? 1.0 / s.value : 1.0});
    }
    set_num_residuals(static_cast<int>(rows_.size()));
    mutable_parameter_block_sizes()->push_back(5);
  }
  bool empty() const { return rows_.empty(); }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* q = parameters[0];
    const double S = q[0], b = q[1], C = q[2], D = q[3], E = q[4];
    if (S < -(1.0 - kMinGradation) * b) return false;  // outside the positive cone: Ceres shrinks the step
    const double ts = p_.sun_zenith_rad;
    const double eDs = std::exp(D * ts), cs2 = std::cos(ts) * std::cos(ts), Is = 1.0 + C * eDs + E * cs2;
    if (!(Is > 0.0)) return false;
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      const Row& r = rows_[i];
      const double x = b * r.u;
      double h, hb;
      if (x < 1e-4) {  // series: h = u (1 - x/2 + x^2/6), h_b = u^2 (-1/2 + x/3 - x^2/8)
        h = r.u * (1.0 - 0.5 * x + x * x / 6.0);
        hb = r.u * r.u * (-0.5 + x / 3.0 - x * x / 8.0);
      } else {
        const double e = std::exp(-x);
        h = (1.0 - e) / b;
        hb = (r.u * e - h) / b;
      }
      const double R = 1.0 + S * h;
      const double eD = std::exp(D * r.gamma), I = 1.0 + C * eD + E * r.cos2;
      const double V = p_.zenith_value * R * I / Is;
      if (!std::isfinite(V)) return false;
      residuals[i] = (V - r.value) * r.inv_scale;
      if (jacobians && jacobians[0]) {
        double* J = jacobians[0] + 5 * i;
        const double sv = V * r.inv_scale;
        J[0] = sv * h / R;
        J[1] = sv * S * hb / R;
        J[2] = sv * (eD / I - eDs / Is);
        J[3] = sv * C * (r.gamma * eD / I - ts * eDs / Is);
        J[4] = sv * (r.cos2 / I - cs2 / Is);
      }
    }
    return true;
  }

 private:
  struct Row {
    double u, gamma, cos2, value, inv_scale;
  };
  const PerezFitProblem& p_;
  std::vector<Row> rows_;
};

PerezFit solve_from(const PerezFitProblem& problem, const PerezCoefficients& start, int max_iterations) {
  std::array<double, 5> p = perez_to_regular(start, problem.zenith_gradation_cosine);

  auto cost = std::make_unique<PerezMapCost>(problem);
  if (cost->empty()) {
    PerezFit none;
    none.message = "no direction with a usable value";
    return none;
  }
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(cost.release(), nullptr, p.data());  // the problem owns it
  for (int i = 0; i < 5; ++i) {
    ceres_problem.SetParameterLowerBound(p.data(), i, kRegularLowerBounds[i]);
    ceres_problem.SetParameterUpperBound(p.data(), i, kRegularUpperBounds[i]);
  }
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_QR;
  options.num_threads = 1;  // the bake parallelises over cells; one thread keeps each fit deterministic
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-10;
  options.gradient_tolerance = 1e-12;
  options.parameter_tolerance = 1e-10;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &ceres_problem, &summary);

  PerezFit fit;
  fit.coefficients = perez_from_regular(p, problem.zenith_gradation_cosine);
  fit.cost = summary.final_cost;
  fit.iterations = static_cast<int>(summary.iterations.size());
  fit.converged = summary.termination_type == ceres::CONVERGENCE && std::isfinite(summary.final_cost);
  // Some maps leave LM crawling along a flat valley in which the sky no longer changes (in A..E
  // this was the thin-atmosphere limit A -> -1, B -> 0-, which (s, b) removes; chromaticity maps
  // can still trade C exp(D gamma) against E cos^2 gamma). A fit whose cost fell by less than
  // kStallTolerance (relative) over its last kStallWindow iterations has converged in what it
  // describes, and counts as converged.
  constexpr int kStallWindow = 100;
  constexpr double kStallTolerance = 1e-4;
  const auto& its = summary.iterations;
  if (!fit.converged && summary.termination_type == ceres::NO_CONVERGENCE && std::isfinite(summary.final_cost) &&
      its.size() > static_cast<std::size_t>(kStallWindow)) {
    const double before = its[its.size() - 1 - kStallWindow].cost;
    fit.converged = before - summary.final_cost <= kStallTolerance * summary.final_cost;
  }
  if (!fit.converged) fit.message = summary.message;
  return fit;
}

}  // namespace

PerezFit fit_perez(const PerezFitProblem& problem, std::span<const PerezCoefficients> starts) {
  // Two stages, to afford many starts: every start runs a few iterations (enough to fall into
  // its basin), then the kFinalists lowest-cost ones run to convergence. A tie keeps the earlier
  // start, so the result does not depend on anything but the inputs.
  constexpr int kScoutIterations = 12, kFinalists = 4, kMaxIterations = 500;
  std::vector<PerezFit> scouts;
  for (const PerezCoefficients& start : starts) scouts.push_back(solve_from(problem, start, kScoutIterations));
  std::vector<std::size_t> order(scouts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double ca = std::isfinite(scouts[a].cost) ? scouts[a].cost : HUGE_VAL;
    const double cb = std::isfinite(scouts[b].cost) ? scouts[b].cost : HUGE_VAL;
    return ca < cb;
  });
  PerezFit best;
  bool have = false;
  for (std::size_t n = 0; n < order.size() && n < static_cast<std::size_t>(kFinalists); ++n) {
    PerezFit fit = solve_from(problem, scouts[order[n]].coefficients, kMaxIterations);
    fit.iterations += scouts[order[n]].iterations;
    const bool better = !have || (fit.converged && !best.converged) ||
                        (fit.converged == best.converged && fit.cost < best.cost);
    if (better) {
      best = std::move(fit);
      have = true;
    }
  }
  return best;
}

std::vector<PerezCoefficients> default_perez_starts(PerezResidual residual) {
  // The fit has local minima in (A, B): a sky that brightens toward the horizon can be fitted by
  // a large positive A with a strongly negative B or by a small A with a mild B. So the
  // gradation term starts from a grid of shapes, the indicatrix from the CIE clear sky (luminance)
  // or Preetham's T = 3 chromaticity.
  std::vector<PerezCoefficients> starts;
  const bool luminance = residual == PerezResidual::kRelative;
  const double C = luminance ? 10.0 : 0.21, D = luminance ? -3.0 : -1.1, E = luminance ? 0.45 : 0.035;
  for (double A : {-1.0, -0.3, 0.3, 1.5})
    for (double B : {-0.2, -1.0, -3.0}) starts.push_back({A, B, C, D, E});
  if (luminance) {
    starts.push_back({-0.927, -0.639, 5.257, -2.215, 0.169});  // Preetham T = 3
    starts.push_back({0.0, -1.0, 0.1, -1.0, 0.0});             // nearly uniform
  } else {
    starts.push_back({-0.311, -0.276, 0.186, -1.786, 0.0202});  // Preetham y, T = 3
    starts.push_back({0.0, -1.0, 0.0, -1.0, 0.0});              // uniform
  }
  return starts;
}

}  // namespace skyrender
