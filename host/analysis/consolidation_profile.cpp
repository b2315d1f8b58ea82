#include "host/analysis/consolidation_profile.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "host/analysis/consolidation_fit.hpp"

namespace cohdem::consolidation {

namespace {

constexpr int kMaxIterations = 1000;
// Regime I's slope is at most this fraction of lambda (the former rule's threshold). A line as
// steep as regime II would fit regime II's straight part as well as the formula does, and P0
// would drift up that straight part with nothing in the data to hold it.
constexpr double kGentlest = 0.7;
constexpr int kGridPerStep = 3;                     // grid points of ln P0 per step of the data's ln x
constexpr int kRefinements = 2;                     // halvings of that step where the likelihood is
const double kRefinedLikelihood = std::exp(-10.0);  // above this fraction of its largest value
constexpr double kLogAlphaBound = 4;                // alpha within [0.018, 55]: the fits never need more
// A grid point this much less likely than the best (cost higher by 100 s^2) stays out of the
// bootstrap: resampling the same residuals moves cost differences by about 2 sqrt(100) s^2.
const double kIrrelevantWeight = std::exp(-50.0);

// The formula from P0 on, with ln(x/P0) = `log_ratio`, m = 1/Phi_M, b = 1/Phi0, and its
// derivatives in lambda, m, ln alpha and b.
struct Formula {
  double g, d_lambda, d_m, d_log_alpha, d_b;
};

Formula formula(double log_ratio, double lambda, double m, double alpha, double b) {
  const double v = (b - m) / lambda - log_ratio;  // ln(P1/x)
  const double av = alpha * v;
  // B = ln[1 - exp(-u)] and u dB/du = u / (e^u - 1), u = (P1/x)^alpha, accurate at both ends.
  double bracket, u_slope;
  if (av > 700) {
    bracket = 0;
    u_slope = 0;
  } else if (av < -50) {
    const double u = std::exp(av);
    bracket = av - u / 2;
    u_slope = 1 - u / 2;
  } else {
    const double u = std::exp(av);
    bracket = u > 30 ? -std::exp(-u) : std::log(-std::expm1(-u));
    u_slope = u > 700 ? 0 : u / std::expm1(u);
  }
  Formula f;
  f.g = b - lambda * (log_ratio + bracket / alpha);
  f.d_lambda = -log_ratio - bracket / alpha + u_slope * (b - m) / lambda;
  f.d_m = u_slope;
  f.d_log_alpha = lambda / alpha * bracket - lambda * v * u_slope;
  f.d_b = 1 - u_slope;
  return f;
}

// The least-squares problem at one P0. Parameters: lambda, m = 1/Phi_M, ln alpha, then per
// curve b = 1/Phi0 and the slope's fraction s / lambda, within [0, kGentlest].
class Problem {
 public:
  Problem(const std::vector<Curve>& curves, double log_p0) : curves_(curves), log_p0_(log_p0) {
    for (const Curve& c : curves) rows_ += int(c.x.size());
  }

  int parameters() const { return 3 + 2 * int(curves_.size()); }

  bool valid(const Eigen::VectorXd& q) const {
    if (!q.allFinite() || q(0) <= 0 || q(1) <= 1 || std::abs(q(2)) > kLogAlphaBound) return false;
    for (std::size_t c = 0; c < curves_.size(); ++c)
      if (q(3 + 2 * c) <= q(1)) return false;  // Phi0 < Phi_M: P1 > P0
    return true;
  }

  // Weighted residuals in Phi, model - data, and their Jacobian.
  Eigen::VectorXd residuals(const Eigen::VectorXd& q, Eigen::MatrixXd& jacobian) const {
    Eigen::VectorXd r(rows_);
    jacobian.setZero(rows_, parameters());
    const double lambda = q(0), m = q(1), alpha = std::exp(q(2));
    int row = 0;
    for (std::size_t c = 0; c < curves_.size(); ++c) {
      const Curve& curve = curves_[c];
      const int ib = 3 + 2 * int(c), it = ib + 1;
      const double b = q(ib), fraction = q(it);
      const Formula at_p0 = formula(0, lambda, m, alpha, b);
      for (std::size_t k = 0; k < curve.x.size(); ++k, ++row) {
        const double log_ratio = std::log(curve.x[k]) - log_p0_;
        const bool above = log_ratio >= 0;
        const Formula f = above ? formula(log_ratio, lambda, m, alpha, b) : at_p0;
        const double inverse_phi = above ? f.g : f.g - lambda * fraction * log_ratio;
        // d Phi = -Phi^2 d(1/Phi)
        const double w = std::sqrt(curve.weight), scale = -w / (inverse_phi * inverse_phi);
        jacobian(row, 0) = scale * (above ? f.d_lambda : f.d_lambda - fraction * log_ratio);
        jacobian(row, 1) = scale * f.d_m;
        jacobian(row, 2) = scale * f.d_log_alpha;
        jacobian(row, ib) = scale * f.d_b;
        if (!above) jacobian(row, it) = -scale * lambda * log_ratio;
        r(row) = w * (1 / inverse_phi - curve.phi[k]);
      }
    }
    return r;
  }

 private:
  const std::vector<Curve>& curves_;
  double log_p0_;
  int rows_ = 0;
};

Eigen::VectorXd pack(const ProfilePoint& p) {
  const int curves = int(p.inverse_phi0.size());
  Eigen::VectorXd q(3 + 2 * curves);
  q(0) = p.lambda;
  q(1) = p.inverse_phi_m;
  q(2) = p.log_alpha;
  for (int c = 0; c < curves; ++c) {
    q(3 + 2 * c) = p.inverse_phi0[c];
    q(4 + 2 * c) = p.slope_fraction[c];
  }
  return q;
}

void unpack(const Eigen::VectorXd& q, ProfilePoint& p) {
  p.lambda = q(0);
  p.inverse_phi_m = q(1);
  p.log_alpha = q(2);
  for (std::size_t c = 0; c < p.inverse_phi0.size(); ++c) {
    p.inverse_phi0[c] = q(3 + 2 * c);
    p.slope_fraction[c] = q(4 + 2 * c);
  }
}

// Levenberg-Marquardt from `start` (its log_p0 is the P0 fitted at).
ProfilePoint fit_at(const std::vector<Curve>& curves, const ProfilePoint& start) {
  const Problem problem(curves, start.log_p0);
  ProfilePoint out = start;
  out.cost = INFINITY;
  out.converged = false;
  Eigen::VectorXd q = pack(start);
  if (!problem.valid(q)) return out;
  Eigen::MatrixXd jac, trial_jac;
  Eigen::VectorXd r = problem.residuals(q, jac);
  double cost = r.squaredNorm();
  if (!std::isfinite(cost)) return out;
  const int n = problem.parameters();
  double damping = 1e-3;
  int iterations = 0;
  for (; iterations < kMaxIterations; ++iterations) {
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::VectorXd g = jac.transpose() * r;
    bool stepped = false, settled = false;
    for (int tries = 0; tries < 20 && !stepped; ++tries) {
      Eigen::MatrixXd a = jtj;
      Eigen::VectorXd descent = g;
      for (int i = 0; i < n; ++i) a(i, i) = jtj(i, i) * (1 + damping);
      for (int i = 0; i < n; ++i) {
        // A parameter the data do not see (a curve's slope with no state below P0), or a slope
        // at a bound that the cost pushes beyond it, stays put.
        const bool slope = i >= 3 && (i - 3) % 2 == 1;
        const bool pinned = slope && ((q(i) <= 0 && g(i) > 0) || (q(i) >= kGentlest && g(i) < 0));
        if (jtj(i, i) > 0 && !pinned) continue;
        a.row(i).setZero();
        a.col(i).setZero();
        a(i, i) = 1;
        descent(i) = 0;
      }
      Eigen::VectorXd trial = q - a.ldlt().solve(descent);
      for (std::size_t c = 0; c < curves.size(); ++c) trial(4 + 2 * c) = std::clamp(trial(4 + 2 * c), 0.0, kGentlest);
      if (problem.valid(trial)) {
        const Eigen::VectorXd rt = problem.residuals(trial, trial_jac);
        const double trial_cost = rt.squaredNorm();
        if (std::isfinite(trial_cost) && trial_cost < cost) {
          settled = cost - trial_cost <= 1e-12 * cost;
          q = trial;
          r = rt;
          jac.swap(trial_jac);
          cost = trial_cost;
          damping = std::max(1e-12, damping / 3);
          stepped = true;
          break;
        }
      }
      damping *= 4;
    }
    if (!stepped || settled) break;  // no step lowers the cost: a minimum, to rounding
  }
  unpack(q, out);
  out.cost = cost;
  out.converged = iterations < kMaxIterations;
  return out;
}

// 1/Phi of the data at ln x = `log_x`, linear in ln x between states, the end values beyond.
double data_at(const Curve& c, double log_x) {
  std::size_t k = 1;
  while (k + 1 < c.x.size() && std::log(c.x[k]) < log_x) ++k;
  const double x0 = std::log(c.x[k - 1]), x1 = std::log(c.x[k]);
  const double t = std::clamp((log_x - x0) / (x1 - x0), 0.0, 1.0);
  return 1 / c.phi[k - 1] + t * (1 / c.phi[k] - 1 / c.phi[k - 1]);
}

// A start at P0 = exp(log_p0): lambda the steepest slope over three steps (single steps are
// too noisy), Phi_M just above the densest state, Phi0 the data's at P0, s half its bound.
ProfilePoint initial_guess(const std::vector<Curve>& curves, double log_p0, double log_alpha) {
  ProfilePoint p;
  p.log_p0 = log_p0;
  double steepest = 0, densest = 0;
  for (const Curve& c : curves) {
    for (std::size_t k = 0; k + 3 < c.x.size(); ++k)
      steepest = std::max(steepest, -(1 / c.phi[k + 3] - 1 / c.phi[k]) / std::log(c.x[k + 3] / c.x[k]));
    densest = std::max(densest, *std::max_element(c.phi.begin(), c.phi.end()));
  }
  p.lambda = steepest > 0 ? steepest : 0.1;
  p.inverse_phi_m = 1 / std::min(densest + 0.01, 0.999);
  p.log_alpha = log_alpha;
  for (const Curve& c : curves) {
    p.inverse_phi0.push_back(std::max(data_at(c, log_p0), p.inverse_phi_m + 1e-3));
    p.slope_fraction.push_back(kGentlest / 2);
  }
  return p;
}

// exp(-(cost - min)/(2 s^2)), s^2 the residual variance of the best fit.
std::vector<double> likelihoods(const std::vector<Curve>& curves, const std::vector<ProfilePoint>& profile) {
  double best = INFINITY, states = 0;
  for (const ProfilePoint& p : profile)
    if (std::isfinite(p.cost)) best = std::min(best, p.cost);
  for (const Curve& c : curves) states += c.weight * double(c.x.size());
  const double parameters = 4 + 2 * double(curves.size());  // P0 counted
  const double variance = std::max(best / std::max(states - parameters, 1.0), 1e-300);
  std::vector<double> l(profile.size(), 0.0);
  for (std::size_t j = 0; j < profile.size(); ++j)
    if (std::isfinite(profile[j].cost)) l[j] = std::exp(-(profile[j].cost - best) / (2 * variance));
  return l;
}

// The likelihoods times the trapezoid rule's weights in ln P0 (the grid need not be even).
std::vector<double> likelihood_weights(const std::vector<Curve>& curves, const std::vector<ProfilePoint>& profile) {
  std::vector<double> w = likelihoods(curves, profile);
  const std::size_t n = profile.size();
  if (n < 2) return w;
  for (std::size_t j = 0; j < n; ++j)
    w[j] *= (profile[std::min(j + 1, n - 1)].log_p0 - profile[j == 0 ? 0 : j - 1].log_p0) / 2;
  return w;
}

}  // namespace

double two_regime_curve(double x, double p0, double lambda, double phi_m, double alpha, double phi0, double slope) {
  const double log_ratio = std::log(x / p0);
  if (log_ratio >= 0) return formula(log_ratio, lambda, 1 / phi_m, alpha, 1 / phi0).g;
  return formula(0, lambda, 1 / phi_m, alpha, 1 / phi0).g - slope * log_ratio;
}

std::vector<double> p0_grid(const std::vector<Curve>& curves) {
  constexpr int m = kConsolidationMinimumPoints;
  if (curves.empty()) return {};
  double lo = INFINITY, hi = INFINITY, step = 0;
  for (const Curve& c : curves) {
    const int n = int(c.x.size());
    if (n < m) return {};
    lo = std::min(lo, std::log(c.x.front()));
    hi = std::min(hi, std::log(c.x[n - m]));
    step += std::log(c.x.back() / c.x.front()) / (n - 1) / double(curves.size());
  }
  if (hi < lo) return {};
  const int intervals = int(std::ceil((hi - lo) / step * kGridPerStep - 1e-9));
  std::vector<double> grid;
  for (int j = 0; j <= intervals; ++j) grid.push_back(intervals == 0 ? lo : lo + (hi - lo) * j / intervals);
  return grid;
}

std::vector<ProfilePoint> fit_profile(const std::vector<Curve>& curves, const std::vector<double>& grid) {
  std::vector<ProfilePoint> profile(grid.size());
  // Every point from three starts of its own (lambda and alpha trade off along a long valley,
  // and one start may end in the wrong branch of it), then a sweep up the grid and one down,
  // each point taking its neighbour's fit when that started there ends lower: a chain of
  // neighbours alone could stay in a wrong branch all along.
  for (std::size_t j = 0; j < grid.size(); ++j) {
    profile[j] = fit_at(curves, initial_guess(curves, grid[j], std::log(0.3)));
    for (double log_alpha : {0.0, std::log(3.0)}) {
      const ProfilePoint p = fit_at(curves, initial_guess(curves, grid[j], log_alpha));
      if (p.cost < profile[j].cost) profile[j] = p;
    }
  }
  const auto take_neighbour = [&](std::size_t j, std::size_t neighbour) {
    ProfilePoint start = profile[neighbour];
    start.log_p0 = grid[j];
    const ProfilePoint p = fit_at(curves, start);
    if (p.cost < profile[j].cost) profile[j] = p;
  };
  for (std::size_t j = 1; j < grid.size(); ++j) take_neighbour(j, j - 1);
  for (std::size_t j = grid.size() - 1; j-- > 0;) take_neighbour(j, j + 1);
  // Where the likelihood is not negligible, the grid halved twice: a joint fit's likelihood
  // can be narrower than the coarse grid's step, and the average would stick to grid points.
  for (int pass = 0; pass < kRefinements; ++pass) {
    const std::vector<double> l = likelihoods(curves, profile);
    std::vector<ProfilePoint> refined;
    for (std::size_t j = 0; j < profile.size(); ++j) {
      refined.push_back(profile[j]);
      if (j + 1 == profile.size() || std::max(l[j], l[j + 1]) < kRefinedLikelihood) continue;
      ProfilePoint start = profile[j].cost <= profile[j + 1].cost ? profile[j] : profile[j + 1];
      start.log_p0 = (profile[j].log_p0 + profile[j + 1].log_p0) / 2;
      refined.push_back(fit_at(curves, start));
    }
    profile = std::move(refined);
  }
  return profile;
}

std::vector<ProfilePoint> refit_profile(const std::vector<Curve>& curves, const std::vector<ProfilePoint>& start,
                                        const std::vector<bool>& relevant) {
  std::vector<ProfilePoint> profile = start;
  for (std::size_t j = 0; j < start.size(); ++j) {
    if (relevant[j]) {
      profile[j] = fit_at(curves, start[j]);
    } else {
      profile[j].cost = INFINITY;
    }
  }
  return profile;
}

std::vector<bool> relevant_points(const std::vector<Curve>& curves, const std::vector<ProfilePoint>& profile) {
  const std::vector<double> w = likelihood_weights(curves, profile);
  const double largest = *std::max_element(w.begin(), w.end());
  std::vector<bool> relevant;
  for (double x : w) relevant.push_back(x > kIrrelevantWeight * largest);
  return relevant;
}

Average average_over_p0(const std::vector<Curve>& curves, const std::vector<ProfilePoint>& profile) {
  const std::vector<double> w = likelihood_weights(curves, profile);
  const std::size_t nc = curves.size();
  double total = 0, largest = 0;
  for (double x : w) {
    total += x;
    largest = std::max(largest, x);
  }
  Average a;
  if (!(total > 0)) {
    a.log_p0 = a.log_p0_spread = a.lambda = a.phi_m = a.alpha = NAN;
    a.phi0.assign(nc, NAN);
    a.slope.assign(nc, NAN);
    return a;
  }
  // The level c = 1/Phi0 + lambda ln P0 of the formula does not depend on P0: it is what is
  // averaged, Phi0 then read off the averaged curve at the averaged P0.
  double log_alpha = 0, inverse_phi_m = 0;
  std::vector<double> level(nc, 0.0);
  a.slope.assign(nc, 0.0);
  a.converged = true;
  for (std::size_t j = 0; j < profile.size(); ++j) {
    if (w[j] == 0) continue;
    const ProfilePoint& p = profile[j];
    const double f = w[j] / total;
    a.log_p0 += f * p.log_p0;
    a.lambda += f * p.lambda;
    inverse_phi_m += f * p.inverse_phi_m;
    log_alpha += f * p.log_alpha;
    for (std::size_t c = 0; c < nc; ++c) {
      level[c] += f * (p.inverse_phi0[c] + p.lambda * p.log_p0);
      a.slope[c] += f * p.lambda * p.slope_fraction[c];
    }
    if (w[j] > 1e-3 * largest && !p.converged) a.converged = false;
  }
  for (std::size_t j = 0; j < profile.size(); ++j)
    a.log_p0_spread += w[j] / total * std::pow(profile[j].log_p0 - a.log_p0, 2);
  a.log_p0_spread = std::sqrt(a.log_p0_spread);
  a.phi_m = 1 / inverse_phi_m;
  a.alpha = std::exp(log_alpha);
  for (std::size_t c = 0; c < nc; ++c) a.phi0.push_back(1 / (level[c] - a.lambda * a.log_p0));
  return a;
}

std::vector<double> averaged_prediction(const std::vector<Curve>& curves, const std::vector<ProfilePoint>& profile,
                                        int c) {
  const std::vector<double> w = likelihood_weights(curves, profile);
  double total = 0;
  for (double x : w) total += x;
  std::vector<double> phi(curves[c].x.size(), 0.0);
  for (std::size_t j = 0; j < profile.size(); ++j) {
    if (w[j] == 0) continue;
    const ProfilePoint& p = profile[j];
    for (std::size_t k = 0; k < phi.size(); ++k)
      phi[k] += w[j] / total /
                two_regime_curve(curves[c].x[k], std::exp(p.log_p0), p.lambda, 1 / p.inverse_phi_m,
                                 std::exp(p.log_alpha), 1 / p.inverse_phi0[c], p.lambda * p.slope_fraction[c]);
  }
  return phi;
}

}  // namespace cohdem::consolidation
