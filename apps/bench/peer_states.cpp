#include "bench/peer_states.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "bench/workloads.hpp"
#include "kernels/periodic_cell.hpp"

namespace cohdem::app {

PeerState peer_state_a(const std::string& dir, int n) { return peer_state(dir, "A", n); }

SystemState with_contacts(const PeerState& peer, const ContactParams& p) {
  SystemState st;
  st.particles = peer.particles;
  st.cell.length[0] = peer.length[0];
  st.cell.length[1] = peer.length[1];
  PeriodicCell cell;
  cell.length[0] = peer.length[0];
  cell.length[1] = peer.length[1];
  const int n = st.particles.size();
  double d_max = 0;
  for (double d : st.particles.diameter) d_max = std::max(d_max, d);
  const int bx = std::max(3, int(peer.length[0] / d_max)), by = std::max(3, int(peer.length[1] / d_max));
  std::vector<std::vector<int>> bins(bx * by);
  const auto bin_of = [&](int k) {
    return std::min(bx - 1, int(st.particles.sx[k] * bx)) + bx * std::min(by - 1, int(st.particles.sy[k] * by));
  };
  for (int k = 0; k < n; ++k) bins[bin_of(k)].push_back(k);
  std::vector<std::vector<int>> partners(n);
  for (int i = 0; i < n; ++i) {
    const int cx = bin_of(i) % bx, cy = bin_of(i) / bx;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        for (int j : bins[(cx + dx + bx) % bx + bx * ((cy + dy + by) % by)]) {
          if (j <= i) continue;
          double rx, ry;
          cell.separation(st.particles.sx[i], st.particles.sy[i], st.particles.sx[j], st.particles.sy[j], rx, ry);
          if (std::hypot(rx, ry) < 0.5 * (st.particles.diameter[i] + st.particles.diameter[j]))
            partners[i].push_back(j);
        }
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    std::sort(partners[i].begin(), partners[i].end());
    for (int j : partners[i]) {
      double rx, ry;
      cell.separation(st.particles.sx[i], st.particles.sy[i], st.particles.sx[j], st.particles.sy[j], rx, ry);
      const double h = std::hypot(rx, ry) - 0.5 * (st.particles.diameter[i] + st.particles.diameter[j]);
      st.contacts.normal_force[st.contacts.add_pair(i, j, kContact)] = -p.k_n * h;
    }
  }
  return st;
}

}  // namespace cohdem::app
