#pragma once
// A jittered square lattice of polydisperse disks with random velocities: a small, dense,
// colliding system for conservation and determinism tests.
#include <random>

#include "disk_setup.hpp"

namespace cohdem::test {

inline std::vector<Disk> lattice_gas(int side_count, double spacing, double speed, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, speed);
  std::vector<Disk> disks;
  double px = 0, py = 0, m_total = 0;
  for (int a = 0; a < side_count; ++a) {
    for (int b = 0; b < side_count; ++b) {
      const double d = 0.5 + 0.5 * u(rng);
      Disk q{(a + 0.5) * spacing + 0.02 * g(rng), (b + 0.5) * spacing + 0.02 * g(rng), d, d * d};
      q.vx = g(rng);
      q.vy = g(rng);
      q.omega = g(rng);
      px += q.m * q.vx;
      py += q.m * q.vy;
      m_total += q.m;
      disks.push_back(q);
    }
  }
  for (Disk& q : disks) {  // zero total momentum
    q.vx -= px / m_total;
    q.vy -= py / m_total;
  }
  return disks;
}

}  // namespace cohdem::test
