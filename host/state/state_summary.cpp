#include "host/state/state_summary.hpp"

#include <cmath>

#include "kernels/contact_law.hpp"

namespace cohdem {

StateSummary summarize(const SystemState& st, double zero_force) {
  StateSummary s;
  const int n = st.particles.size();
  double area = 0;
  for (double d : st.particles.diameter) area += M_PI * d * d / 4.0;
  s.phi = area / (st.cell.length[0] * st.cell.length[1]);
  int plus = 0, minus = 0, zero = 0;
  const ContactSnapshot& c = st.contacts;
  for (int p = 0; p < c.size(); ++p) {
    const double f = c.normal_force[p];
    if (f > zero_force)
      ++plus;
    else if (f < -zero_force)
      ++minus;
    else
      ++zero;
    if (c.state[p] & kDistant) ++s.distant;
  }
  const double per = n > 0 ? 2.0 / n : 0.0;
  s.z = per * c.size();
  s.z_plus = per * plus;
  s.z_minus = per * minus;
  s.z_zero = per * zero;
  return s;
}

}  // namespace cohdem
