#include "host/analysis/state_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "host/state/rattlers.hpp"
#include "host/state/state_summary.hpp"
#include "kernels/contact_law.hpp"

namespace cohdem {

Histogram histogram(const std::vector<double>& values, int bins) {
  Histogram h;
  if (values.empty() || bins < 1) return h;
  double lo = *std::min_element(values.begin(), values.end()), hi = *std::max_element(values.begin(), values.end());
  if (hi <= lo) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double width = (hi - lo) / bins;
  for (int b = 0; b <= bins; ++b) h.edges.push_back(lo + b * width);
  h.density.assign(bins, 0.0);
  for (double v : values) h.density[std::min(bins - 1, int((v - lo) / width))] += 1.0;
  for (double& d : h.density) d /= values.size() * width;
  return h;
}

ContactChanges contact_changes(const ContactSnapshot& before, const ContactSnapshot& after) {
  const auto contacts = [](const ContactSnapshot& c) {
    std::vector<std::pair<int, int>> out;
    for (int q = 0; q < c.size(); ++q)
      if (c.state[q] & kContact) out.emplace_back(c.i[q], c.j[q]);
    return out;
  };
  const auto a = contacts(before), b = contacts(after);
  std::vector<std::pair<int, int>> common;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
  ContactChanges c;
  c.maintained = int(common.size());
  c.destroyed = int(a.size() - common.size());
  c.created = int(b.size() - common.size());
  return c;
}

StateAnalysis analyze_state(const SystemState& st, const SystemState* previous, const AnalysisSettings& s) {
  StateAnalysis r;
  const int n = st.particles.size();
  const ContactSnapshot& c = st.contacts;
  r.pressure_reduced = s.pressure_reduced;
  r.summary = summarize(st, s.zero_force);
  std::vector<int> coordination(n, 0);
  double sum_fn = 0;
  for (int q = 0; q < c.size(); ++q) {
    ++coordination[c.i[q]];
    ++coordination[c.j[q]];
    sum_fn += c.normal_force[q];
  }
  int pairs22 = 0;
  for (int q = 0; q < c.size(); ++q) pairs22 += coordination[c.i[q]] == 2 && coordination[c.j[q]] == 2;
  r.x22 = c.size() > 0 ? double(pairs22) / c.size() : 0.0;
  if (s.f0 == 0 && n > 0) {
    const std::vector<bool> rattler = find_rattlers(c.i, c.j, c.normal_force, n, s.zero_force);
    r.rattlers = int(std::count(rattler.begin(), rattler.end(), true));
    r.x0 = double(r.rattlers) / n;
    r.z_star = r.x0 < 1 ? r.summary.z / (1 - r.x0) : NAN;
  } else {
    r.z_star = r.summary.z;
  }
  r.mean_fn = c.size() > 0 ? sum_fn / c.size() : NAN;
  const StateSummary& m = r.summary;
  r.mean_fn_predicted = m.z > 0 ? 7 * M_PI * s.d_max * st.pressure / (9 * m.z * m.phi) : NAN;
  const double unit = s.f0 > 0 ? s.f0 : st.pressure * s.d_max;
  std::vector<double> in_f0, over_p;
  for (double f : c.normal_force) {
    if (unit > 0) in_f0.push_back(f / unit);
    if (st.pressure > 0) over_p.push_back(f / (st.pressure * s.d_max));
  }
  r.fn = histogram(in_f0, s.histogram_bins);
  r.fn_over_p = histogram(over_p, s.histogram_bins);
  if (previous) r.changes = contact_changes(previous->contacts, c);
  r.fabric = fabric_of(st);
  const double mean = 0.5 * (st.stress[0][0] + st.stress[1][1]);
  const double shear = 0.5 * (st.stress[0][1] + st.stress[1][0]);
  r.q_over_p = mean != 0 ? std::hypot(0.5 * (st.stress[0][0] - st.stress[1][1]), shear) / mean : NAN;
  r.density = density_correlation(st, s.mesh);
  return r;
}

}  // namespace cohdem
