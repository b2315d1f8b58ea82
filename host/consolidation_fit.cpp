#include "host/consolidation_fit.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace cohdem {

double consolidation_curve(double x, double lambda, double phi_m, double alpha, double p0, double phi0) {
  const double p1 = p0 * std::exp((1 / phi0 - 1 / phi_m) / lambda);
  // ln[1 - exp(-u)] with u = (P1/x)^alpha, written to stay accurate for small and large u.
  const double u = std::pow(p1 / x, alpha);
  const double log_bracket = u > 30 ? -std::exp(-u) : std::log(-std::expm1(-u));
  return 1 / phi0 - lambda * (std::log(x / p0) + log_bracket / alpha);
}

namespace {

constexpr int kMinimumPoints = kConsolidationMinimumPoints;
constexpr int kMaxIterations = 200;

// The fit from state `start` on (P0 = x[start], Phi0 = phi[start]).
ConsolidationFit fit_from(const std::vector<double>& x, const std::vector<double>& phi, int start, double steepest) {
  ConsolidationFit f;
  const int n = int(x.size());
  f.p0 = x[start];
  f.phi0 = phi[start];
  f.points = n - start;

  // Levenberg-Marquardt on (lambda, Phi_M, ln alpha), numerical Jacobian.
  Eigen::Vector3d q(steepest, *std::max_element(phi.begin(), phi.end()) + 0.01, 0.0);
  const auto residuals = [&](const Eigen::Vector3d& v) {
    Eigen::VectorXd r(f.points);
    for (int k = 0; k < f.points; ++k)
      r(k) = consolidation_curve(x[start + k], v(0), v(1), std::exp(v(2)), f.p0, f.phi0) - 1 / phi[start + k];
    return r;
  };
  const auto valid = [&](const Eigen::Vector3d& v) { return v(0) > 0 && v(1) > f.phi0 && v(1) < 1.0; };
  double damping = 1e-3;
  Eigen::VectorXd r = residuals(q);
  double cost = r.squaredNorm();
  const auto jacobian = [&] {
    Eigen::MatrixXd jac(f.points, 3);
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d h = q;
      const double step = 1e-7 * std::max(1.0, std::abs(q(c)));
      h(c) += step;
      jac.col(c) = (residuals(h) - r) / step;
    }
    return jac;
  };
  // One damped step that lowers the cost; false when none does (a minimum, or the bounds).
  // Sets `settled` when the gain is down to rounding.
  bool settled = false;
  const auto improve = [&] {
    const Eigen::MatrixXd jac = jacobian();
    const Eigen::Matrix3d jtj = jac.transpose() * jac;
    const Eigen::Vector3d g = jac.transpose() * r;
    for (int tries = 0; tries < 20; ++tries, damping *= 4) {
      Eigen::Matrix3d a = jtj;
      a.diagonal() *= 1 + damping;
      const Eigen::Vector3d trial = q - a.ldlt().solve(g);
      if (!valid(trial)) continue;
      const Eigen::VectorXd rt = residuals(trial);
      if (!rt.allFinite() || rt.squaredNorm() >= cost) continue;
      const double gain = cost - rt.squaredNorm();
      q = trial;
      r = rt;
      cost = rt.squaredNorm();
      damping = std::max(1e-12, damping / 3);
      settled = gain < 1e-15 * std::max(cost, 1e-30);
      return true;
    }
    return false;
  };
  int iterations = 0;
  while (iterations < kMaxIterations && !settled && improve()) ++iterations;
  const Eigen::MatrixXd jac = jacobian();  // at the solution, for the covariance
  f.converged = iterations < kMaxIterations && std::isfinite(cost);
  f.lambda = q(0);
  f.phi_m = q(1);
  f.alpha = std::exp(q(2));
  f.p1 = f.p0 * std::exp((1 / f.phi0 - 1 / f.phi_m) / f.lambda);
  f.rms = std::sqrt(cost / f.points);
  if (f.points > 3) {
    const Eigen::Matrix3d cov = (jac.transpose() * jac).inverse() * (cost / (f.points - 3));
    f.lambda_error = std::sqrt(cov(0, 0));
    f.phi_m_error = std::sqrt(cov(1, 1));
    f.alpha_error = f.alpha * std::sqrt(cov(2, 2));  // from the error of ln alpha
  }
  return f;
}

}  // namespace

ConsolidationFit fit_consolidation(const std::vector<double>& x, const std::vector<double>& phi) {
  const int n = int(x.size());
  if (n < kMinimumPoints) return {};
  // Slopes -d(1/Phi)/d(ln x) over windows of three steps: single steps are too noisy.
  constexpr int kWindow = 3;
  std::vector<double> slope(n - kWindow);
  for (int k = 0; k + kWindow < n; ++k)
    slope[k] = -(1 / phi[k + kWindow] - 1 / phi[k]) / std::log(x[k + kWindow] / x[k]);
  const double steepest = *std::max_element(slope.begin(), slope.end());
  int start = 0;
  while (start + 1 < int(slope.size()) && slope[start] < 0.7 * steepest) ++start;
  // The window that first reaches it holds the junction: its earliest state whose fit is as
  // good as the window's best to 50% (a regime-I point left in raises the residual much more).
  std::vector<ConsolidationFit> fits;
  double best = INFINITY;
  for (int k = start; k <= start + kWindow - 1 && k + kMinimumPoints <= n; ++k) {
    fits.push_back(fit_from(x, phi, k, steepest));
    if (fits.back().converged) best = std::min(best, fits.back().rms);
  }
  for (const ConsolidationFit& f : fits)
    if (f.converged && f.rms <= 1.5 * best) return f;
  return fit_from(x, phi, std::max(0, n - kMinimumPoints), steepest);
}

}  // namespace cohdem
