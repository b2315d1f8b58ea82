#include "host/analysis/consolidation_fit.hpp"

#include <algorithm>
#include <random>

#include "host/analysis/consolidation_profile.hpp"
#include "host/state/statistics.hpp"

namespace cohdem {

double consolidation_curve(double x, double lambda, double phi_m, double alpha, double p0, double phi0) {
  const double p1 = p0 * std::exp((1 / phi0 - 1 / phi_m) / lambda);
  // ln[1 - exp(-u)] with u = (P1/x)^alpha, written to stay accurate for small and large u.
  const double u = std::pow(p1 / x, alpha);
  const double log_bracket = u > 30 ? -std::exp(-u) : std::log(-std::expm1(-u));
  return 1 / phi0 - lambda * (std::log(x / p0) + log_bracket / alpha);
}

namespace {

using consolidation::Curve;

// The parameters the single-run bootstrap spreads.
struct Replicates {
  std::vector<double> lambda, phi_m, alpha, log_p0, phi0;

  // A replicate whose fit failed everywhere (no finite average) is left out.
  void add(const consolidation::Average& a) {
    if (!std::isfinite(a.lambda)) return;
    lambda.push_back(a.lambda);
    phi_m.push_back(a.phi_m);
    alpha.push_back(a.alpha);
    log_p0.push_back(a.log_p0);
    phi0.push_back(a.phi0[0]);
  }
};

}  // namespace

ConsolidationFit fit_consolidation(const std::vector<double>& x, const std::vector<double>& phi,
                                   const BootstrapOptions& bootstrap) {
  std::vector<Curve> curves(1);
  curves[0].x = x;
  curves[0].phi = phi;
  const std::vector<double> grid = consolidation::p0_grid(curves);
  if (grid.empty()) return {};
  const std::vector<consolidation::ProfilePoint> profile = consolidation::fit_profile(curves, grid);
  const consolidation::Average a = consolidation::average_over_p0(curves, profile);
  if (!std::isfinite(a.lambda)) return {};  // no finite fit at any P0 (a NaN among the data)

  ConsolidationFit f;
  f.converged = a.converged;
  f.lambda = a.lambda;
  f.phi_m = a.phi_m;
  f.alpha = a.alpha;
  f.p0 = std::exp(a.log_p0);
  f.phi0 = a.phi0[0];
  f.p1 = f.p0 * std::exp((1 / f.phi0 - 1 / f.phi_m) / f.lambda);
  f.regime_i_slope = a.slope[0];
  double squares = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (x[k] < f.p0) continue;
    const double r = consolidation_curve(x[k], f.lambda, f.phi_m, f.alpha, f.p0, f.phi0) - 1 / phi[k];
    squares += r * r;
    ++f.points;
  }
  f.rms = std::sqrt(squares / f.points);
  if (bootstrap.replicates <= 0) return f;

  // Residuals about the averaged model, centred and scaled by sqrt(n / (n - p)) for the six
  // fitted parameters (lambda, Phi_M, alpha, Phi0, s, P0), so that their spread is the noise's.
  const std::vector<double> fitted = consolidation::averaged_prediction(curves, profile, 0);
  const int n = int(x.size());
  std::vector<double> residuals(n);
  double mean = 0;
  for (int k = 0; k < n; ++k) mean += (residuals[k] = phi[k] - fitted[k]) / n;
  const double scale = std::sqrt(double(n) / std::max(n - 6, 1));
  for (double& r : residuals) r = (r - mean) * scale;
  std::mt19937_64 rng(bootstrap.seed);
  Replicates spread;
  const std::vector<bool> relevant = consolidation::relevant_points(curves, profile);
  std::vector<Curve> replicate = curves;
  for (int b = 0; b < bootstrap.replicates; ++b) {
    for (int k = 0; k < n; ++k) replicate[0].phi[k] = fitted[k] + residuals[rng() % n];
    spread.add(consolidation::average_over_p0(replicate, consolidation::refit_profile(replicate, profile, relevant)));
  }
  f.replicates = int(spread.lambda.size());
  f.lambda_error = central_half_width(spread.lambda);
  f.phi_m_error = central_half_width(spread.phi_m);
  f.alpha_error = central_half_width(spread.alpha);
  f.p0_error = f.p0 * std::max(central_half_width(spread.log_p0), a.log_p0_spread);
  f.phi0_error = central_half_width(spread.phi0);
  return f;
}

}  // namespace cohdem
