// Conservation laws of the integrator: energy without dissipation (error falling as dt^2) and
// momentum in every case.
#include <gtest/gtest.h>

#include <cmath>

#include "lattice_gas.hpp"

namespace cohdem::test {
namespace {

double total_energy(const DemCore& core, const StepTotals& t, double k_n) {
  const ContactSnapshot c = copy_to_host(core.contacts());
  double elastic = 0.0;
  for (double fn : c.normal_force) elastic += fn * fn / (2.0 * k_n);
  return t.kinetic_translation + t.kinetic_rotation + elastic;
}

// Largest relative energy deviation over a fixed simulated time.
double energy_error(double dt_fraction) {
  ContactParams p;
  p.f0 = 0.0;
  p.zeta = 0.0;
  p.mu = 0.0;
  p.mu_r = 0.0;
  const int side = 10;
  const double spacing = 1.05;
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(side * spacing);
  place(core, lattice_gas(side, spacing, 1.0, 11), cell);
  StepTotals t = core.evaluate(cell);
  const double e0 = total_energy(core, t, p.k_n);
  const double dt = dt_fraction * std::sqrt(0.25 / p.k_n);
  const int steps = int(std::lround(2.0 / dt));
  double worst = 0.0;
  int collisions_seen = 0;
  for (int k = 0; k < steps; ++k) {
    t = core.step(dt, cell, cell);
    collisions_seen = std::max(collisions_seen, t.touching);
    if (k % 20 == 0) worst = std::max(worst, std::abs(total_energy(core, t, p.k_n) - e0) / e0);
  }
  EXPECT_GT(collisions_seen, 5);
  return worst;
}

TEST(Conservation, EnergyWithoutDissipationErrorFallsAsDtSquared) {
  const double coarse = energy_error(0.05);
  const double fine = energy_error(0.025);
  EXPECT_LT(coarse, 1e-2);
  const double order = std::log2(coarse / fine);
  EXPECT_GT(order, 1.6) << "coarse " << coarse << " fine " << fine;
  EXPECT_LT(order, 2.6) << "coarse " << coarse << " fine " << fine;
}

struct Features {
  double f0, mu, mu_r, e_n;
};

class Momentum : public ::testing::TestWithParam<Features> {};

TEST_P(Momentum, TotalMomentumConserved) {
  const Features f = GetParam();
  ContactParams p;
  p.f0 = f.f0;
  p.mu = f.mu;
  p.mu_r = f.mu_r;
  p.zeta = zeta_of(f.e_n);
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(10 * 1.02);
  place(core, lattice_gas(10, 1.02, 0.3, 5), cell);
  core.evaluate(cell);
  const double dt = 0.05 * std::sqrt(0.25 / p.k_n);
  for (int k = 0; k < 5000; ++k) core.step(dt, cell, cell);
  const ParticleSnapshot s = copy_to_host(core.particles());
  double px = 0, py = 0, scale = 0;
  for (int k = 0; k < s.size(); ++k) {
    px += s.mass[k] * s.vx[k];
    py += s.mass[k] * s.vy[k];
    scale += s.mass[k] * std::hypot(s.vx[k], s.vy[k]);
  }
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(std::abs(px), 1e-12 * scale + 1e-14);
  EXPECT_LT(std::abs(py), 1e-12 * scale + 1e-14);
}

INSTANTIATE_TEST_SUITE_P(AllFeatures, Momentum,
                         ::testing::Values(Features{0.0, 0.0, 0.0, 1.0}, Features{0.0, 0.5, 0.0, 0.015},
                                           Features{1.0, 0.5, 0.0, 0.015}, Features{1.0, 0.5, 0.005, 0.3}));

}  // namespace
}  // namespace cohdem::test
