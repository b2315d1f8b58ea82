#include "host/elastic/elastic_network.hpp"

#include <cmath>

#include "host/state/rattlers.hpp"
#include "host/state/state_summary.hpp"
#include "kernels/periodic_cell.hpp"

namespace cohdem {
namespace {

constexpr double kThresholdMargin = 1e-9;  // relative: a clipped force sits at its bound to rounding

}  // namespace

ElasticNetwork elastic_network(const SystemState& state, const ContactParams& params, double zero_force) {
  const ParticleSnapshot& p = state.particles;
  const ContactSnapshot& c = state.contacts;
  ElasticNetwork net;
  net.disk_count = p.size();
  net.area = state.cell.length[0] * state.cell.length[1];
  net.rolling = params.mu_r > 0.0;
  net.k_n = params.k_n;
  net.k_t = params.k_t;
  net.k_r = net.rolling ? params.k_r : 0.0;
  const StateSummary summary = summarize(state, zero_force);
  net.phi = summary.phi;
  net.z = summary.z;

  const PeriodicCell cell = periodic_cell_of(state.cell);
  std::vector<Bond> all;
  all.reserve(c.size());
  for (int q = 0; q < c.size(); ++q) {
    Bond b;
    b.i = c.i[q];
    b.j = c.j[q];
    b.pair = q;
    cell.separation(p.sx[b.i], p.sy[b.i], p.sx[b.j], p.sy[b.j], b.rx, b.ry);
    b.distance = std::hypot(b.rx, b.ry);
    b.nx = b.rx / b.distance;
    b.ny = b.ry / b.distance;
    b.radius_i = 0.5 * p.diameter[b.i];
    b.radius_j = 0.5 * p.diameter[b.j];
    const double h = b.distance - b.radius_i - b.radius_j;
    b.contact = (c.state[q] & kContact) != 0;
    b.f_n = c.normal_force[q];
    b.f_t = c.tangential_force[q];
    b.gamma = c.rolling_moment[q];
    if (b.contact) {
      b.f_ne = -params.k_n * h;
      b.k_n = net.k_n;
      b.k_t = net.k_t;
      b.k_r = net.k_r;
    } else {
      b.k_n = params.d0 > 0.0 ? -params.f0 / params.d0 : 0.0;
    }
    all.push_back(b);
  }

  const std::vector<bool> rattler = params.f0 > 0.0
                                        ? std::vector<bool>(net.disk_count, false)
                                        : find_rattlers(c.i, c.j, c.normal_force, net.disk_count, zero_force);
  net.active.assign(net.disk_count, -1);
  for (int k = 0; k < net.disk_count; ++k)
    if (!rattler[k]) net.active[k] = net.active_count++;
  for (const Bond& b : all) {
    if (rattler[b.i] || rattler[b.j]) continue;
    if (b.contact) {
      const double bound = b.f_ne * (1.0 - kThresholdMargin);
      const unsigned char s = c.state[b.pair];
      const bool sliding = (s & kSliding) || std::abs(b.f_t) >= params.mu * bound;
      const bool rolling = net.rolling && ((s & kRollingLimit) || std::abs(b.gamma) >= params.mu_r * bound);
      if (sliding || rolling) net.at_threshold.push_back(int(net.bonds.size()));
    }
    net.bonds.push_back(b);
  }
  return net;
}

}  // namespace cohdem
