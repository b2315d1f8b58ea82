// Stress control (MODEL.md section 4) and equilibrium (section 5): samples compressed from a loose
// random state end equilibrated by all four criteria, with sigma_1 and sigma_2 at P.
#include <gtest/gtest.h>

#include "host/protocol/preparation.hpp"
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

// The shipped scenes' numerics (twice the built-in default's time step, local damping) on 100
// disks: the same four criteria in a third of the time of 200 undamped disks.
TEST(StressControl, CohesiveDisksReachPStar0p1) {
  expect_equilibrated_at_pressure(scene_of(R"(
[numerics]
dt_fraction = 0.1
local_damping = 0.3
[sample]
N = 100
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

// The kick takes the dashpots' share of the stress at the new strain rates (cell_control.hpp):
// with the mass going to zero, the new rates are those at which the linearised stress is P,
// A (sigma - P) = W (e' - e_measured), and with W = 0 the kick is the explicit one.
TEST(CellControl, MasslessKickBalancesTheLinearisedStress) {
  CellControlSettings settings = CellControlSettings::isotropic(0.01);
  const double pressure = 0.01;
  settings.mass = 1e-18;
  settings.max_strain_rate = 1e3;  // out of the way
  const double stress[2][2] = {{0.004, 0.0}, {0.0, 0.007}};
  StressResponse response;
  const double w[2][2] = {{30.0, 4.0}, {4.0, 20.0}};
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) response.viscous[a][b] = w[a][b];
  response.rate[0] = -0.02;
  response.rate[1] = -0.01;
  CellState cell;
  cell.length[0] = 10.0;
  cell.length[1] = 12.0;
  cell.rate[0] = 0.3;  // what the cell had: forgotten by a massless cell
  cell.rate[1] = -0.1;
  CellControl(settings).end_step(cell, stress, response, 1e-4);
  const double area = 120.0, e[2] = {cell.rate[0] / 10.0, cell.rate[1] / 12.0};
  for (int a = 0; a < 2; ++a) {
    const double balance =
        area * (stress[a][a] - pressure) - (w[a][0] * (e[0] - response.rate[0]) + w[a][1] * (e[1] - response.rate[1]));
    EXPECT_NEAR(balance, 0.0, 1e-9) << "axis " << a;
  }
  // No contacts: the explicit half-kick M dr = (dt / 2) (A / L)(sigma - P).
  settings.mass = 2.0;
  CellState free_cell;
  free_cell.length[0] = free_cell.length[1] = 10.0;
  CellControl(settings).end_step(free_cell, stress, StressResponse{}, 1e-2);
  EXPECT_NEAR(free_cell.rate[0], 0.5e-2 * 10.0 * (0.004 - 0.01) / 2.0, 1e-15);
  EXPECT_NEAR(free_cell.rate[1], 0.5e-2 * 10.0 * (0.007 - 0.01) / 2.0, 1e-15);
}

// A cell a thousand times lighter than (F1 / a) T0^2 compresses a type-1 sample (the hard-disk
// fluid at rest, MODEL.md section 6) at the capped rate, never faster, and settles at P: the
// kicks are stable as the mass goes to zero. (Explicit kicks diverged below about 0.01.)
TEST(StressControl, LightCellIsCappedAndSettles) {
  const Scene scene = scene_of(R"(
[sample]
N = 150
phi = 0.36
seed = 5
[program]
P_star = 0.01
[numerics]
dt_fraction = 0.1
cell_mass = 1e-3
[output]
timeseries_every = 1
)");
  SystemState start = hard_disk_fluid(scene.grains, scene.sample.n, scene.sample.phi, 5, scene.sample.mc_sweeps);
  start.pressure = scene.program.pressure;
  Simulation sim(scene, start, false);
  sim.set_cell_control(stress_control_for(scene, scene.program.pressure, start.particles));
  sim.set_local_damping(scene.numerics.local_damping, scene.numerics.local_damping_settle_time);
  const EquilibriumCriterion criterion = criterion_for(scene, scene.program.pressure, true);
  const RelaxResult r = sim.relax(criterion, 400.0, scene.numerics.check_every);
  ASSERT_TRUE(r.equilibrated) << "failed: " << r.last_check.failed() << " after " << r.simulated_time;
  for (int a = 0; a < 2; ++a) EXPECT_NEAR(sim.stress()[a][a], scene.program.pressure, criterion.stress_tolerance());
  EXPECT_GT(sim.solid_fraction(), 0.6);  // it really was compressed
  // Every step's drift: |L(t + dt) - L(t)| <= eps_dot_max L(t) dt, and the cap was reached.
  const std::vector<TimeSeriesRow> rows = sim.take_timeseries();
  const double cap = scene.numerics.inertia_number / scene.inertial_time();
  double fastest = 0;
  for (size_t k = 1; k < rows.size(); ++k)
    fastest = std::max({fastest, std::abs(rows[k].L1 - rows[k - 1].L1) / (sim.dt() * rows[k - 1].L1),
                        std::abs(rows[k].L2 - rows[k - 1].L2) / (sim.dt() * rows[k - 1].L2)});
  EXPECT_LE(fastest, cap * (1 + 1e-9));
  EXPECT_GT(fastest, 0.99 * cap);  // the light cell compresses the loose fluid at the cap
}

// The cell's mass in its two units (docs/NUMERICS.md, "Stress control"): (F1 / a) T0^2, here
// F1 = P a and T0 = sqrt(m / P) without adhesion, or the grains' total mass.
TEST(StressControl, CellMassInItsUnits) {
  const std::string base = "[material]\nF0 = 0.0\n[sample]\nN = 40\n[program]\nP_over_KN = 1e-4\n[numerics]\n";
  const Scene per_force = scene_of(base + "cell_mass = 0.5\n");
  const Scene per_sample = scene_of(base + "cell_mass = 0.5\ncell_mass_unit = \"sample\"\n");
  const SystemState s = random_sample(per_force.grains, 40, 0.36, 1);
  double grains = 0;
  for (double m : s.particles.mass) grains += m;
  const double p = per_force.program.pressure, mass_max = per_force.grains.mass_max;
  // (F1 / a) T0^2 = P (m / P) = m: the mass of the largest disk.
  EXPECT_NEAR(stress_control_for(per_force, p, s.particles).mass, 0.5 * mass_max, 1e-12);
  EXPECT_NEAR(stress_control_for(per_sample, p, s.particles).mass, 0.5 * grains, 1e-12);
  EXPECT_GT(grains, 40 * mass_max / 4);  // diameters in [a/2, a]: masses in [m/4, m]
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
