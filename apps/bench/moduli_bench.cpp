// `cohdem bench --moduli`: cost of the elastic moduli (network, assembly, CHOLMOD factorization,
// the solves) on the dense peer states, and on the 10976-disk one tiled 3 x 3 (98784 disks).
#include <fmt/core.h>
#include <sys/resource.h>

#include <chrono>

#include "bench/bench_options.hpp"
#include "bench/peer_states.hpp"
#include "bench/workloads.hpp"
#include "exit_codes.hpp"
#include "host/elastic/moduli.hpp"

namespace cohdem::app {
namespace {

double max_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // kilobytes on Linux
}

}  // namespace

int moduli_bench(const BenchOptions& o) {
  const ContactParams params = workload_params("A");
  fmt::print("cohdem bench --moduli: dense peer states A (cohesionless, mu_R = 0.01 a), no geometric terms\n");
  fmt::print("{:>6} {:>7} {:>8} {:>7} {:>10} {:>10} {:>9} {:>8} {:>8} {:>11} {:>11} {:>11} {:>11}\n", "N", "bonds",
             "rattlers", "dofs", "network_s", "assembly_s", "factor_s", "solve_s", "total_s", "cholmod_MiB",
             "max_rss_MiB", "B", "G");
  for (const int n : o.moduli_sizes) {
    const SystemState st = with_contacts(peer_state_a(o.data_dir, n), params);
    const auto t0 = std::chrono::steady_clock::now();
    const ElasticNetwork net = elastic_network(st, params, 0.0);
    const double network_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const ModuliResult m = compute_moduli(net, {});
    const double total = network_s + m.assembly_seconds + m.factorization_seconds + m.solve_seconds;
    fmt::print(
        "{:>6} {:>7} {:>8} {:>7} {:>10.3f} {:>10.3f} {:>9.3f} {:>8.3f} {:>8.3f} {:>11.1f} {:>11.1f} {:>11.5g} "
        "{:>11.5g}{}\n",
        n, m.bonds, m.rattlers, m.dofs, network_s, m.assembly_seconds, m.factorization_seconds, m.solve_seconds, total,
        m.factor_memory / 1048576.0, max_rss_mib(), m.bulk, m.shear, m.stable ? "" : "  UNSTABLE at " + m.failed_dof);
    std::fflush(stdout);
  }
  return kExitSuccess;
}

}  // namespace cohdem::app
