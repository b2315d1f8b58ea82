// `cohdem bench --moduli`: cost of the elastic moduli (network, assembly, CHOLMOD factorization,
// the solves) on the dense peer states, and on the 10976-disk one tiled 3 x 3 (98784 disks).
#include <fmt/core.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "bench/lammps_data.hpp"
#include "bench/workloads.hpp"
#include "commands.hpp"
#include "host/moduli.hpp"
#include "kernels/periodic_cell.hpp"

namespace cohdem::app {
namespace {

// The peer state repeated `tiles` x `tiles` times (a periodic state stays one).
PeerState tiled(const PeerState& peer, int tiles) {
  PeerState out;
  const int n = peer.particles.size();
  out.particles.resize(n * tiles * tiles);
  out.length[0] = peer.length[0] * tiles;
  out.length[1] = peer.length[1] * tiles;
  int k = 0;
  for (int ty = 0; ty < tiles; ++ty) {
    for (int tx = 0; tx < tiles; ++tx) {
      for (int q = 0; q < n; ++q, ++k) {
        out.particles.sx[k] = (peer.particles.sx[q] + tx) / tiles;
        out.particles.sy[k] = (peer.particles.sy[q] + ty) / tiles;
        out.particles.diameter[k] = peer.particles.diameter[q];
        out.particles.mass[k] = peer.particles.mass[q];
        out.particles.inertia[k] = peer.particles.inertia[q];
      }
    }
  }
  return out;
}

// The state's contacts (overlapping pairs) found on a grid of bins, with their elastic normal
// forces; the peer files carry no history, so F_T = Gamma = 0.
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
          if (std::hypot(rx, ry) < 0.5 * (st.particles.diameter[i] + st.particles.diameter[j])) partners[i].push_back(j);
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
      st.contacts.i.push_back(i);
      st.contacts.j.push_back(j);
      st.contacts.state.push_back(kContact);
      st.contacts.normal_force.push_back(-p.k_n * h);
      st.contacts.tangential_force.push_back(0.0);
      st.contacts.rolling_moment.push_back(0.0);
    }
  }
  return st;
}

double max_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // kilobytes on Linux
}

}  // namespace

int moduli_bench(const BenchOptions& o) {
  const std::string dir = o.data_dir.empty() ? default_data_dir() : o.data_dir;
  const ContactParams params = workload_params("A");
  fmt::print("cohdem bench --moduli: dense peer states A (cohesionless, mu_R = 0.01 a), no geometric terms\n");
  fmt::print("{:>6} {:>7} {:>8} {:>7} {:>10} {:>10} {:>9} {:>8} {:>8} {:>11} {:>11} {:>11} {:>11}\n", "N", "bonds",
             "rattlers", "dofs", "network_s", "assembly_s", "factor_s", "solve_s", "total_s", "cholmod_MiB",
             "max_rss_MiB", "B", "G");
  for (const std::string& size : split(o.moduli_sizes)) {
    const int n = std::stoi(size);
    const PeerState peer = n == 98784 ? tiled(read_lammps_data(dir + "/stateA_10976.data"), 3)
                                      : read_lammps_data(dir + "/stateA_" + size + ".data");
    const SystemState st = with_contacts(peer, params);
    const auto t0 = std::chrono::steady_clock::now();
    const ElasticNetwork net = elastic_network(st, params, 0.0);
    const double network_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const ModuliResult m = compute_moduli(net, {});
    const double total = network_s + m.assembly_seconds + m.factorization_seconds + m.solve_seconds;
    fmt::print("{:>6} {:>7} {:>8} {:>7} {:>10.3f} {:>10.3f} {:>9.3f} {:>8.3f} {:>8.3f} {:>11.1f} {:>11.1f} {:>11.5g} "
               "{:>11.5g}{}\n",
               n, m.bonds, m.rattlers, m.dofs, network_s, m.assembly_seconds, m.factorization_seconds,
               m.solve_seconds, total, m.factor_memory / 1048576.0, max_rss_mib(), m.bulk, m.shear,
               m.stable ? "" : "  UNSTABLE at " + m.failed_dof);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace cohdem::app
