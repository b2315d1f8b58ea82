#include "host/analysis/failure_points.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "host/state/statistics.hpp"

namespace cohdem {
namespace {

// The imposed (p, q) of a path state; a probe imposes sigma_11 and sigma_22.
std::pair<double, double> imposed_pq(const PathPoint& q) {
  return {0.5 * (q.imposed[0] + q.imposed[1]), 0.5 * (q.imposed[1] - q.imposed[0])};
}

}  // namespace

double ProbeDirection::bracket() const { return 0.5 * std::hypot(failed_p - held_p, failed_q - held_q); }

std::vector<ProbeDirection> probe_directions(const std::vector<StateRecord>& records, double ocr) {
  std::vector<ProbeDirection> out;
  bool open = false;  // a direction under way
  for (const StateRecord& r : records) {
    if (r.branch != Branch::probe || !r.path.on_path) {
      open = false;
      continue;
    }
    const PathPoint& point = r.path;
    if (!open || out.back().theta != point.theta || out.back().p0 != point.p0 || out.back().failed) {
      ProbeDirection d;
      d.p0 = point.p0;
      d.consolidation = point.p0 * ocr;
      d.theta = point.theta;
      d.held_p = point.p0;  // the start state, isotropic at p0
      out.push_back(d);
      open = true;
    }
    ProbeDirection& d = out.back();
    const auto [p, q] = imposed_pq(point);
    if (point.failed) {
      d.failed = true;
      d.failed_p = p, d.failed_q = q;
    } else {
      d.held_p = p, d.held_q = q;
    }
  }
  return out;
}

std::vector<FailurePoint> failure_points(const std::vector<ProbeDirection>& directions) {
  // Grouped by consolidation pressure (to 1e-9 relative: the same nominal pressure in every
  // sample) and direction.
  std::map<std::pair<long long, double>, std::vector<const ProbeDirection*>> groups;
  for (const ProbeDirection& d : directions)
    groups[{std::llround(std::log(d.consolidation) * 1e9), d.theta}].push_back(&d);
  std::vector<FailurePoint> out;
  for (const auto& [key, members] : groups) {
    FailurePoint f;
    f.consolidation = members.front()->consolidation;
    f.theta = key.second;
    f.samples = int(members.size());
    std::vector<double> p, q, bracket;
    for (const ProbeDirection* d : members) {
      if (!d->failed) continue;
      p.push_back(d->p() / f.consolidation);
      q.push_back(d->q() / f.consolidation);
      bracket.push_back(d->bracket() / f.consolidation);
    }
    f.failed = int(p.size());
    if (f.failed > 0) {
      double sp = 0, sq = 0;
      std::tie(f.p, sp) = mean_and_deviation(p);
      std::tie(f.q, sq) = mean_and_deviation(q);
      f.p_error = sp / std::sqrt(double(f.failed));
      f.q_error = sq / std::sqrt(double(f.failed));
      f.bracket = mean_and_deviation(bracket).first;
    }
    out.push_back(f);
  }
  std::sort(out.begin(), out.end(), [](const FailurePoint& a, const FailurePoint& b) {
    return a.consolidation != b.consolidation ? a.consolidation < b.consolidation : a.theta < b.theta;
  });
  return out;
}

CamClayFit fit_cam_clay(const std::vector<FailurePoint>& points) {
  CamClayFit fit;
  std::vector<const FailurePoint*> used;
  for (const FailurePoint& f : points)
    if (f.failed > 0 && f.p < 1) used.push_back(&f);  // beyond p_c the ellipse has no branch
  fit.points = int(used.size());
  if (fit.points < 2) return fit;
  // q'^2 = A p'(1 - p') + B (1 - p'), A = M^2, B = M^2 t.
  Eigen::MatrixXd design(fit.points, 2);
  Eigen::VectorXd rhs(fit.points);
  for (int k = 0; k < fit.points; ++k) {
    const double p = used[k]->p, q = used[k]->q;
    design(k, 0) = p * (1 - p);
    design(k, 1) = 1 - p;
    rhs(k) = q * q;
  }
  const Eigen::Vector2d ab = design.colPivHouseholderQr().solve(rhs);
  if (!(ab(0) > 0)) {  // no ellipse opens upwards through these points
    fit.points = 0;
    return fit;
  }
  fit.m = std::sqrt(ab(0));
  fit.t = ab(1) / ab(0);
  double sum = 0;
  for (const FailurePoint* f : used) {
    const double e2 = ab(0) * f->p * (1 - f->p) + ab(1) * (1 - f->p);
    const double d = std::abs(f->q) - std::sqrt(std::max(0.0, e2));
    sum += d * d;
  }
  fit.rms = std::sqrt(sum / fit.points);
  return fit;
}

}  // namespace cohdem
