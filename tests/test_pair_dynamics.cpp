// Two-disk dynamics against analytic results of the contact law (SPEC section 3).
#include <gtest/gtest.h>

#include <cmath>

#include "disk_setup.hpp"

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

TEST(ContactLaw, IsolatedPairRelaxesToEquilibriumOverlap) {
  ContactParams p;  // F0 = 1, K_N = 1e5: h0 = 1e-5
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(10.0);
  place(core, {{4.0, 5.0, 1.0, 1.0}, {4.9 + 0.5e-3, 5.0, 0.8, 0.64}}, cell);
  core.evaluate(cell);
  const double dt = 0.05 * std::sqrt(0.64 / p.k_n);
  for (int k = 0; k < 200000; ++k) core.step(dt, cell, cell);
  double rx, ry;
  separation(core, cell, rx, ry);
  const double h = std::hypot(rx, ry) - 0.9;
  EXPECT_NEAR(-h, p.f0 / p.k_n, 1e-4 * p.f0 / p.k_n);
  const StepTotals t = core.evaluate(cell);
  EXPECT_LT(t.max_force, 1e-9);
}

}  // namespace
}  // namespace cohdem::test
