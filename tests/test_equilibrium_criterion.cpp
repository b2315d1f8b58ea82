// The equilibrium criterion (MODEL.md section 5) is taken on the static forces: a state whose net
// forces vanish only because a dashpot carries them is moving, not balanced, and is refused
// even though its total forces and its kinetic energy pass.
#include <gtest/gtest.h>

#include <cmath>

#include "disk_setup.hpp"
#include "host/dynamics/equilibrium.hpp"

namespace cohdem::test {
namespace {

EquilibriumCriterion fixed_cell_criterion(const ContactParams& p) {
  return EquilibriumCriterion(EquilibriumSpec{}, /*f1=*/p.f0, 0.0, 1.0, /*stress_controlled=*/false);
}

// Two unit disks pressed 100 times the force tolerance past their equilibrium overlap, separating
// at exactly the speed at which the normal dashpot cancels that excess.
TEST(EquilibriumCriterion, RefusesAStateWhoseNormalDashpotCarriesTheForceTolerance) {
  ContactParams p;
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(10.0);
  const EquilibriumCriterion criterion = fixed_cell_criterion(p);
  const double excess = 100.0 * criterion.force_tolerance();
  const double overlap = (p.f0 + excess) / p.k_n;
  const double alpha = 2.0 * p.zeta * std::sqrt(0.5 * p.k_n);
  const double v = excess / alpha;  // relative separation speed
  place(core, {{5.0, 5.0, 1.0, 1.0, -0.5 * v, 0.0}, {6.0 - overlap, 5.0, 1.0, 1.0, 0.5 * v, 0.0}}, cell);
  const StepTotals totals = core.evaluate(cell);

  // What a criterion on the total forces would have seen: balance, and almost no motion.
  ASSERT_LT(totals.max_force, 1e-3 * criterion.force_tolerance());
  ASSERT_LT((totals.kinetic_translation + totals.kinetic_rotation) / 2, 1e-3 * criterion.kinetic_tolerance());

  const EquilibriumCheck c = criterion.check(totals, core.static_balance(), cell.area(), 2);
  EXPECT_FALSE(c.force);
  EXPECT_TRUE(c.kinetic);
  EXPECT_FALSE(c.converged());
  EXPECT_NEAR(c.max_force, excess, 1e-9);
  EXPECT_NEAR(c.max_dashpot_force, excess, 1e-9);
  EXPECT_EQ(c.failed(), "force");
}

// The same with the optional rolling dashpot carrying 10 times the moment tolerance.
TEST(EquilibriumCriterion, RefusesAStateWhoseRollingDashpotCarriesTheMomentTolerance) {
  ContactParams p;
  p.mu_r = 0.005;
  p.zeta_r = 0.3;
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(10.0);
  const EquilibriumCriterion criterion = fixed_cell_criterion(p);
  const double gamma = 10.0 * criterion.moment_tolerance();
  const double alpha_r = 2.0 * p.zeta_r * std::sqrt(0.5 / 8.0 * p.k_r);  // I = m d^2 / 8
  const double omega = gamma / (2.0 * alpha_r);  // omega_i - omega_j = 2 omega: the dashpot cancels gamma
  place_counter_rotating_pair(core, cell, omega, gamma);
  const StepTotals totals = core.evaluate(cell);

  ASSERT_LT(totals.max_torque, 1e-3 * criterion.moment_tolerance());
  ASSERT_LT((totals.kinetic_translation + totals.kinetic_rotation) / 2, criterion.kinetic_tolerance());
  const EquilibriumCheck c = criterion.check(totals, core.static_balance(), cell.area(), 2);
  EXPECT_FALSE(c.moment);
  EXPECT_TRUE(c.force);
  EXPECT_FALSE(c.converged());
  EXPECT_NEAR(c.max_dashpot_moment, gamma, 1e-12);
}

// At rest the static and total forces agree, and a balanced pair passes.
TEST(EquilibriumCriterion, AcceptsAPairAtRestAtItsEquilibriumOverlap) {
  ContactParams p;
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(10.0);
  place(core, {{5.0, 5.0, 1.0, 1.0}, {6.0 - p.f0 / p.k_n, 5.0, 1.0, 1.0}}, cell);
  const StepTotals totals = core.evaluate(cell);
  const EquilibriumCheck c = fixed_cell_criterion(p).check(totals, core.static_balance(), cell.area(), 2);
  EXPECT_TRUE(c.converged()) << c.failed();
  EXPECT_EQ(c.max_dashpot_force, 0.0);
}

}  // namespace
}  // namespace cohdem::test
