#include "host/analysis/failure_points.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "host/state/statistics.hpp"

namespace cohdem {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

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
    f.start = members.front()->p0 / f.consolidation;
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

double radius_to_surface(double m, double t, double s, double theta) {
  const double c = std::cos(theta * kDegree), sn = std::abs(std::sin(theta * kDegree));
  const double top = 0.5 * (1 - t);
  // The ellipse, q^2 = m^2 (s + t + r c)(1 - s - r c): a r^2 - b r - d = 0.
  const double a = sn * sn + m * m * c * c, b = m * m * c * (1 - 2 * s - t), d = m * m * (s + t) * (1 - s);
  if (a > 0 && b * b + 4 * a * d >= 0) {
    const double r = (b + std::sqrt(b * b + 4 * a * d)) / (2 * a);
    if (r >= 0 && s + r * c <= top) return r;
  }
  // The critical-state line, q = m (p + t), on the wet side.
  const double slope = sn - m * c;
  if (slope > 0) {
    const double r = m * (s + t) / slope;
    if (r >= 0 && s + r * c >= top) return r;
  }
  return HUGE_VAL;
}

namespace {

// The sum of squared radial misses of the points for (m, t); HUGE_VAL when one is never met.
double radial_misses(const std::vector<const FailurePoint*>& used, double m, double t) {
  double sum = 0;
  for (const FailurePoint* f : used) {
    const double model = radius_to_surface(m, t, f->start, f->theta);
    if (!std::isfinite(model)) return HUGE_VAL;
    const double d = std::hypot(f->p - f->start, f->q) - model;
    sum += d * d;
  }
  return sum;
}

}  // namespace

CamClayFit fit_cam_clay(const std::vector<FailurePoint>& points) {
  CamClayFit fit;
  std::vector<const FailurePoint*> used;
  for (const FailurePoint& f : points)
    if (f.failed > 0) used.push_back(&f);
  if (used.size() < 2) return fit;
  // M in (0, 4], t in [0, 4]: a grid of 0.01, then one of 1e-4 about its best.
  double best = HUGE_VAL, m_best = 0, t_best = 0;
  const auto search = [&](double m0, double m1, double t0, double t1, double h) {
    for (double m = m0; m <= m1 + 1e-12; m += h)
      for (double t = t0; t <= t1 + 1e-12; t += h) {
        if (m <= 0 || t < 0) continue;
        const double e = radial_misses(used, m, t);
        if (e < best) best = e, m_best = m, t_best = t;
      }
  };
  search(0.01, 4, 0, 4, 0.01);
  if (!std::isfinite(best)) return fit;
  search(m_best - 0.01, m_best + 0.01, t_best - 0.01, t_best + 0.01, 1e-4);
  fit.points = int(used.size());
  fit.m = m_best;
  fit.t = t_best;
  fit.rms = std::sqrt(best / fit.points);
  return fit;
}

}  // namespace cohdem
