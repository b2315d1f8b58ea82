// Stress control (MODEL.md section 4) and equilibrium (section 5): samples compressed from a loose
// random state end equilibrated by all four criteria, with sigma_1 and sigma_2 at P.
#include <gtest/gtest.h>

#include "host_setup.hpp"

namespace cohdem::test {
namespace {

void expect_equilibrated_at_pressure(const Scene& scene) {
  Simulation sim = stress_controlled(scene);
  const double phi0 = sim.solid_fraction();
  const EquilibriumCriterion criterion = criterion_for(scene, scene.program.pressure, true);
  const RelaxResult r = sim.relax(criterion, scene.program.max_time * scene.inertial_time(), 100);
  ASSERT_TRUE(r.equilibrated) << "failed: " << r.last_check.failed() << " after " << r.simulated_time;
  EXPECT_LT(r.last_check.max_force, criterion.force_tolerance());
  EXPECT_LT(r.last_check.max_moment, criterion.moment_tolerance());
  EXPECT_LT(r.last_check.kinetic_per_grain, criterion.kinetic_tolerance());
  for (int a = 0; a < 2; ++a) {
    EXPECT_NEAR(sim.stress()[a][a], scene.program.pressure, criterion.stress_tolerance()) << "sigma_" << a + 1;
  }
  EXPECT_GT(sim.solid_fraction(), phi0 + 0.2);  // it really was compressed
  EXPECT_GT(sim.coordination(), 2.0);
}

TEST(StressControl, CohesionlessDisksReachPOverKN1e4) {
  expect_equilibrated_at_pressure(scene_of(R"(
[material]
F0 = 0.0
[sample]
N = 200
phi = 0.36
seed = 3
[program]
P_over_KN = 1e-4
max_time = 2000
)"));
}

TEST(StressControl, CohesiveDisksReachPStar0p1) {
  expect_equilibrated_at_pressure(scene_of(R"(
[sample]
N = 200
phi = 0.36
seed = 4
[program]
P_star = 0.1
max_time = 400
)"));
}

TEST(StressControl, StrainRateCapHolds) {
  const Scene scene = scene_of(R"(
[sample]
N = 100
[program]
P_star = 1.0
)");
  Simulation sim = stress_controlled(scene);
  const double cap = scene.numerics.inertia_number / scene.inertial_time();
  double fastest = 0;
  for (int k = 0; k < 60000; ++k) {  // about 5 T0: the cell mass takes 3 T0 to reach the cap
    sim.step();
    for (int a = 0; a < 2; ++a) fastest = std::max(fastest, std::abs(sim.cell().rate[a] / sim.cell().length[a]));
  }
  EXPECT_LE(fastest, cap * (1 + 1e-12));
  EXPECT_GT(fastest, 0.99 * cap);  // a loose sample far below P compresses at the cap
}

TEST(StressControl, BudgetSpentIsReportedNotAccepted) {
  const Scene scene = scene_of(R"(
[sample]
N = 100
[program]
P_star = 0.1
)");
  Simulation sim = stress_controlled(scene);
  const RelaxResult r = sim.relax(criterion_for(scene, scene.program.pressure, true), 1.0, 100);
  EXPECT_FALSE(r.equilibrated);
  EXPECT_NE(r.last_check.failed(), "");
}

}  // namespace
}  // namespace cohdem::test
