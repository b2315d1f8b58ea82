// Two-disk dynamics against analytic results of the contact law (MODEL.md section 3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "disk_setup.hpp"
#include "kernels/integrator.hpp"

namespace cohdem::test {
namespace {

// Two unit disks approaching head-on; returns the ratio of receding to approaching speed.
double measured_restitution(double e_n, double dt_fraction) {
  ContactParams p;
  p.f0 = 0.0;
  p.zeta = zeta_of(e_n);
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(10.0);
  const double v0 = 0.05;
  place(core, {{4.0, 5.0, 1.0, 1.0, +0.5 * v0, 0.0}, {5.0 + 1e-4, 5.0, 1.0, 1.0, -0.5 * v0, 0.0}}, cell);
  core.evaluate(cell);
  const double dt = dt_fraction * std::sqrt(1.0 / p.k_n);
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    const StepTotals t = core.step(dt, cell, cell);
    if (t.touching > 0) touched = true;
    if (touched && t.touching == 0) break;
  }
  EXPECT_TRUE(touched);
  const ParticleSnapshot s = copy_to_host(core.particles());
  return (s.vx[1] - s.vx[0]) / v0;
}

class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, BinaryCollisionWithoutAdhesionMatchesEn) {
  const double e = GetParam();
  EXPECT_NEAR(measured_restitution(e, 0.01), e, 0.01 * e);
}

INSTANTIATE_TEST_SUITE_P(ContactLaw, Restitution, ::testing::Values(0.015, 0.3, 0.9));

// The shipped scenes run at dt_fraction = 0.1 (dt / sqrt(m_min / K_N), docs/NUMERICS.md): for
// the lightest pair the restitution of the default e_N = 0.015 is then 0.0161, 7.6% high; the
// bound below keeps that figure from growing unnoticed.
TEST(ContactLaw, RestitutionAtTheShippedScenesTimeStep) {
  const double e = 0.015, measured = measured_restitution(e, 0.1);
  EXPECT_NEAR(measured, e, 0.1 * e) << "e_N = " << e << ", measured " << measured;
  EXPECT_GT(measured, e);  // velocity Verlet feeds the dashpot a lagging rate: too little damping
}

TEST(ContactLaw, RestitutionErrorShrinksWithTimeStep) {
  const double e = 0.015;
  const double coarse = std::abs(measured_restitution(e, 0.05) - e);
  const double fine = std::abs(measured_restitution(e, 0.0125) - e);
  EXPECT_LT(fine, coarse / 4.0);  // second order in dt: about 16x
}

// Two unit-mass disks touching at h = 0 and receding with relative normal speed v: returns true
// if they end apart (beyond D0).
bool separates(double v) {
  ContactParams p;  // F0 = 1, D0 = 1e-3
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(10.0);
  // Just outside contact (h = 1e-12), so that no dashpot acts at the start.
  place(core, {{4.0, 5.0, 1.0, 1.0, -0.5 * v, 0.0}, {5.0 + 1e-12, 5.0, 1.0, 1.0, +0.5 * v, 0.0}}, cell);
  core.evaluate(cell);
  const double dt = 0.02 * std::sqrt(1.0 / p.k_n);
  for (int k = 0; k < 400000; ++k) {
    core.step(dt, cell, cell);
    double rx, ry;
    separation(core, cell, rx, ry);
    const double h = std::hypot(rx, ry) - 1.0;
    if (h > 2.0 * p.d0) return true;
    if (h < 0.0) return false;  // pulled back into contact
  }
  ADD_FAILURE() << "pair neither separated nor came back";
  return false;
}

TEST(ContactLaw, SeparationThresholdIsSqrt2VStar) {
  const double v_star = std::sqrt(1.0 * 1e-3 / 1.0);  // sqrt(F0 D0 / m)
  EXPECT_TRUE(separates(1.02 * std::sqrt(2.0) * v_star));
  EXPECT_FALSE(separates(0.98 * std::sqrt(2.0) * v_star));
}

// Disks of diameters 1 and 0.8 overlapping by 5e-4, left to move for `steps` steps; returns the
// overlap at the end.
double relaxed_pair_overlap(DemCore& core, const PeriodicCell& cell, int steps) {
  place(core, {{4.0, 5.0, 1.0, 1.0}, {4.9 + 0.5e-3, 5.0, 0.8, 0.64}}, cell);
  core.evaluate(cell);
  const double dt = 0.05 * std::sqrt(0.64 / core.params().k_n);
  for (int k = 0; k < steps; ++k) core.step(dt, cell, cell);
  double rx, ry;
  separation(core, cell, rx, ry);
  return 0.9 - std::hypot(rx, ry);
}

TEST(ContactLaw, IsolatedPairRelaxesToEquilibriumOverlap) {
  ContactParams p;  // F0 = 1, K_N = 1e5: h0 = 1e-5
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(10.0);
  EXPECT_NEAR(relaxed_pair_overlap(core, cell, 200000), p.f0 / p.k_n, 1e-4 * p.f0 / p.k_n);
  const StepTotals t = core.evaluate(cell);
  EXPECT_LT(t.max_force, 1e-9);
}

// Undamped (no dashpot: e_N = 1), an isolated cohesive pair oscillates about h0 for ever; local
// damping brings it to rest at the same overlap h0 = F0 / K_N: it changes no equilibrium.
TEST(LocalDamping, BringsAnUndampedPairToRestAtTheSameEquilibrium) {
  ContactParams p;
  p.zeta = 0.0;
  auto residual_speed = [&](double lambda, double* overlap) {
    DemCore core(p, neighbors_for(p));
    core.set_local_damping(lambda);
    *overlap = relaxed_pair_overlap(core, square_cell(10.0), 20000);
    const ParticleSnapshot s = copy_to_host(core.particles());
    return std::abs(s.vx[1] - s.vx[0]);
  };
  double h_free, h_damped;
  const double v_free = residual_speed(0.0, &h_free), v_damped = residual_speed(0.3, &h_damped);
  EXPECT_GT(v_free, 1e-4);             // still oscillating
  EXPECT_LT(v_damped, 1e-6 * v_free);  // at rest
  EXPECT_NEAR(h_damped, p.f0 / p.k_n, 1e-6 * p.f0 / p.k_n);
}

// Local damping alone would give a compressed chain of unequal disks a net momentum (each disk's
// force is cut by its own |f|); the drift is removed every step, so the total stays zero.
TEST(LocalDamping, KeepsTheTotalMomentumZero) {
  ContactParams p;
  DemCore core(p, neighbors_for(p));
  core.set_local_damping(0.5);
  const PeriodicCell cell = square_cell(10.0);
  place(core, {{3.0, 5.0, 1.0, 1.0}, {3.9, 5.02, 0.8, 0.64}, {4.55, 5.0, 0.5, 0.25}}, cell);
  core.evaluate(cell);
  const double dt = 0.05 * std::sqrt(0.25 / p.k_n);
  double speed = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const StepTotals t = core.step(dt, cell, cell);
    ASSERT_DOUBLE_EQ(t.mass, 1.0 + 0.64 + 0.25);  // the mean velocity removed is the mass-weighted one
    const ParticleSnapshot s = copy_to_host(core.particles());
    double px = 0.0, py = 0.0;
    for (int q = 0; q < 3; ++q) {
      px += s.mass[q] * s.vx[q];
      py += s.mass[q] * s.vy[q];
      speed = std::max(speed, std::hypot(s.vx[q], s.vy[q]));
    }
    ASSERT_LT(std::hypot(px, py), 1e-12) << "step " << k;
  }
  EXPECT_GT(speed, 1e-3);  // the disks did move
}

TEST(LocalDamping, ReducesADrivingForceAndStrengthensABrakingOne) {
  EXPECT_DOUBLE_EQ(locally_damped(2.0, 1.0, 0.3), 1.4);
  EXPECT_DOUBLE_EQ(locally_damped(-2.0, 1.0, 0.3), -2.6);
  EXPECT_DOUBLE_EQ(locally_damped(-2.0, -1.0, 0.3), -1.4);
  EXPECT_DOUBLE_EQ(locally_damped(2.0, 0.0, 0.3), 2.0);
  EXPECT_DOUBLE_EQ(locally_damped(2.0, 1.0, 0.0), 2.0);
}

}  // namespace
}  // namespace cohdem::test
