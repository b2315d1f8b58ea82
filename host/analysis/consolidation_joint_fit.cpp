// fit_consolidation_jointly (consolidation_fit.hpp): a campaign's curves in one fit, and its
// bootstrap over the curves.
#include "host/analysis/consolidation_fit.hpp"

#include <algorithm>
#include <random>

#include "host/analysis/consolidation_profile.hpp"
#include "host/state/statistics.hpp"

namespace cohdem {

namespace {

using consolidation::Curve;
using consolidation::ProfilePoint;

// The curves drawn `count[c]` times, as weights, and the profile's fits restricted to them to
// start from (a curve drawn twice is the same curve counted twice: the same fitted Phi0 and s).
void draw(const std::vector<Curve>& curves, const std::vector<ProfilePoint>& profile, const std::vector<int>& count,
          std::vector<Curve>& drawn, std::vector<ProfilePoint>& start) {
  drawn.clear();
  start = profile;
  for (ProfilePoint& p : start) {
    p.inverse_phi0.clear();
    p.slope_fraction.clear();
  }
  for (std::size_t c = 0; c < curves.size(); ++c) {
    if (count[c] == 0) continue;
    drawn.push_back(curves[c]);
    drawn.back().weight = count[c];
    for (std::size_t j = 0; j < profile.size(); ++j) {
      start[j].inverse_phi0.push_back(profile[j].inverse_phi0[c]);
      start[j].slope_fraction.push_back(profile[j].slope_fraction[c]);
    }
  }
}

}  // namespace

JointConsolidationFit fit_consolidation_jointly(const std::vector<CompressionCurve>& runs,
                                                const BootstrapOptions& bootstrap) {
  std::vector<Curve> curves;
  for (const CompressionCurve& run : runs) {
    if (int(run.pressure.size()) < kConsolidationMinimumPoints) continue;
    Curve c;
    c.x = run.pressure;
    c.phi = run.phi;
    curves.push_back(std::move(c));
  }
  const std::vector<double> grid = consolidation::p0_grid(curves);
  if (grid.empty()) return {};
  const std::vector<ProfilePoint> profile = consolidation::fit_profile(curves, grid);
  const consolidation::Average a = consolidation::average_over_p0(curves, profile);
  if (!std::isfinite(a.lambda)) return {};  // no finite fit at any P0 (a NaN among the data)

  JointConsolidationFit f;
  f.converged = a.converged;
  f.runs = int(curves.size());
  f.lambda = a.lambda;
  f.phi_m = a.phi_m;
  f.alpha = a.alpha;
  f.p0 = std::exp(a.log_p0);
  double squares = 0;
  int points = 0;
  for (std::size_t c = 0; c < curves.size(); ++c)
    for (std::size_t k = 0; k < curves[c].x.size(); ++k) {
      if (curves[c].x[k] < f.p0) continue;
      const double r =
          consolidation_curve(curves[c].x[k], f.lambda, f.phi_m, f.alpha, f.p0, a.phi0[c]) - 1 / curves[c].phi[k];
      squares += r * r;
      ++points;
    }
  f.rms = std::sqrt(squares / points);
  const int n = f.runs;
  if (bootstrap.replicates <= 0 || n < 2) return f;

  std::mt19937_64 rng(bootstrap.seed);
  std::vector<double> lambda, phi_m, alpha, log_p0;
  const std::vector<bool> relevant = consolidation::relevant_points(curves, profile);
  std::vector<Curve> drawn;
  std::vector<ProfilePoint> start;
  for (int b = 0; b < bootstrap.replicates; ++b) {
    std::vector<int> count(n, 0);
    for (int k = 0; k < n; ++k) ++count[rng() % n];
    draw(curves, profile, count, drawn, start);
    const consolidation::Average r =
        consolidation::average_over_p0(drawn, consolidation::refit_profile(drawn, start, relevant));
    if (!std::isfinite(r.lambda)) continue;  // a replicate whose fit failed everywhere
    lambda.push_back(r.lambda);
    phi_m.push_back(r.phi_m);
    alpha.push_back(r.alpha);
    log_p0.push_back(r.log_p0);
  }
  const double scale = std::sqrt(double(n) / (n - 1));
  f.replicates = int(lambda.size());
  f.lambda_error = scale * central_half_width(lambda);
  f.phi_m_error = scale * central_half_width(phi_m);
  f.alpha_error = scale * central_half_width(alpha);
  f.p0_error = f.p0 * std::max(scale * central_half_width(log_p0), a.log_p0_spread);
  return f;
}

}  // namespace cohdem
