// Runs a small colliding cohesive system with every feature on and writes a digest of the final
// state: ctest compares the digests of 1- and 2-thread runs, which must be bitwise equal.
#include <Kokkos_Core.hpp>

#include <cstdio>
#include <fstream>

#include "lattice_gas.hpp"
#include "state_digest.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: determinism_probe OUTPUT_FILE\n");
    return 2;
  }
  Kokkos::ScopeGuard kokkos(argc, argv);
  using namespace cohdem;
  ContactParams p;
  p.mu_r = 0.005;
  DemCore core(p, test::neighbors_for(p));
  const int side = 40;  // 1600 disks: many chunks, so threads really split the work
  PeriodicCell cell = test::square_cell(side * 1.02);
  test::place(core, test::lattice_gas(side, 1.02, 0.3, 9), cell);
  core.evaluate(cell);
  const double dt = 0.05 * std::sqrt(0.25 / p.k_n);
  double virial = 0;
  for (int k = 0; k < 3000; ++k) {
    PeriodicCell mid = cell, after = cell;
    for (int a = 0; a < 2; ++a) {  // slow compression, driven by the summed virial
      const double rate = -0.01 - 1e-6 * virial;
      mid.strain_rate[a] = rate;
      mid.length[a] = cell.length[a] * (1 + 0.5 * rate * dt);
      after.length[a] = cell.length[a] * (1 + rate * dt);
    }
    const StepTotals t = core.step(dt, mid, after);
    virial = t.virial[0][0] + t.virial[1][1];
    cell = after;
  }
  std::ofstream out(argv[1]);
  out << std::hex << test::digest(copy_to_host(core.particles())) << " " << std::hexfloat << virial << "\n";
  std::printf("threads=%d digest written to %s\n", ExecSpace().concurrency(), argv[1]);
  return 0;
}
