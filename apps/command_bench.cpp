// `cohdem bench`: particle-steps per second of the step kernels on the peer benchmark states,
// for several sizes, workloads and thread counts. Each measurement runs in a child process,
// since Kokkos fixes its thread count once per process.
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "bench/lammps_data.hpp"
#include "bench/workloads.hpp"
#include "commands.hpp"
#include "kernels/dem_core.hpp"
#include "kernels/spatial_order.hpp"

namespace cohdem::app {
namespace {

int run_child(const BenchOptions& o) {
  const PeerState peer = read_lammps_data(peer_state_file(o.data_dir, o.child_state, o.child_n));
  const ContactParams params = workload_params(o.child_state);
  DemCore core(params, NeighborSettings{params.f0 > 0 ? params.d0 : 0.0, 0.1, 1.0});
  // Stored along a Hilbert curve, as the engine stores the samples it prepares (LAMMPS likewise
  // sorts its atoms spatially, every 1000 steps by default).
  copy_to_device(reordered(peer.particles, hilbert_order(peer.particles, peer.length)), core.particles());
  PeriodicCell cell;
  cell.length[0] = peer.length[0];
  cell.length[1] = peer.length[1];
  const double dt = 0.05 * std::sqrt(0.25 / params.k_n);  // the peer's time step
  core.set_local_damping(o.local_damping);
  if (o.scalar_pairs) core.set_pair_loop(PairLoop::kScalar);
  core.evaluate(cell);
  for (int k = 0; k < 500; ++k) core.step(dt, cell, cell);  // warm-up
  const int builds_before = core.neighbor_list().builds();
  StepTotals t;
  std::vector<double> blocks;
  for (int r = 0; r < o.repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < o.steps; ++k) t = core.step(dt, cell, cell);
    Kokkos::fence();
    blocks.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(blocks.begin(), blocks.end());
  const double best = blocks.front(), median = blocks[blocks.size() / 2];
  const double steps = double(o.child_n) * o.steps;
  std::printf("RESULT %s %d %d %d %.6f %.6e %.6e %d %.4f %d\n", o.child_state.c_str(), o.child_n,
              ExecSpace().concurrency(), o.steps, best, steps / best, steps / median,
              core.neighbor_list().builds() - builds_before, 2.0 * t.touching / o.child_n, core.contacts().size());
  return 0;
}

}  // namespace

int bench_command(const BenchOptions& o, const std::string& self) {
  if (o.child) return run_child(o);
  const std::string problem = bench_input_problem(o.data_dir, o.states, o.sizes, o.threads);
  if (!problem.empty()) {
    fmt::print(stderr, "cohdem bench: {}\n", problem);
    return 2;
  }
  fmt::print("cohdem bench: {} steps per measurement, best of {} (and median), dt = 0.05 sqrt(m_min/K_N), "
             "skin 0.1 a, local damping {}, backend {}, pair loop {}\n", o.steps, o.repeats, o.local_damping,
             ExecSpace::name(), pair_lanes_available() && !o.scalar_pairs ? "AVX-512 (8 lanes)" : "scalar");
  fmt::print("{:>11} {:>6} {:>7} {:>9} {:>15} {:>9} {:>9} {:>7} {:>8}\n", "workload", "N", "threads", "seconds",
             "particle-steps/s", "median", "rebuilds", "z", "pairs");
  std::map<std::pair<std::string, std::string>, std::map<int, double>> rate;
  for (const std::string& state : split(o.states)) {
    for (const std::string& n : split(o.sizes)) {
      for (const std::string& th : split(o.threads)) {
        std::string cmd = fmt::format("'{}' --threads {} bench --child --child-n {} --child-state {} --steps {} --repeats {} --local-damping {}",
                                      self, th, n, state, o.steps, o.repeats, o.local_damping);
        cmd += fmt::format(" --data '{}'", o.data_dir);
        if (o.scalar_pairs) cmd += " --scalar-pairs";
        FILE* pipe = popen(cmd.c_str(), "r");
        if (!pipe) throw std::runtime_error("cannot start " + cmd);
        char buf[512];
        std::string result;
        while (std::fgets(buf, sizeof buf, pipe)) {
          if (std::string(buf).rfind("RESULT", 0) == 0) result = buf;
        }
        const int rc = pclose(pipe);
        if (rc != 0 || result.empty()) {
          fmt::print(stderr, "cohdem bench: measurement failed: {}\n", cmd);
          return 1;
        }
        std::istringstream in(result.substr(7));
        std::string st;
        int nn, threads, steps, rebuilds, pairs;
        double seconds, ps, median, z;
        in >> st >> nn >> threads >> steps >> seconds >> ps >> median >> rebuilds >> z >> pairs;
        rate[{state, n}][threads] = ps;
        fmt::print("{:>11} {:>6} {:>7} {:>9.3f} {:>15.4g} {:>9.4g} {:>9} {:>7.3f} {:>8}\n", st, nn, threads, seconds, ps,
                   median, rebuilds, z, pairs);
        std::fflush(stdout);
      }
    }
  }
  for (const auto& [key, by_threads] : rate) {
    if (by_threads.count(1) && by_threads.count(2)) {
      fmt::print("2-thread efficiency {:>11} N = {:>6}: {:.1f}%\n", key.first, key.second,
                 100.0 * by_threads.at(2) / (2.0 * by_threads.at(1)));
    }
  }
  return 0;
}

}  // namespace cohdem::app
