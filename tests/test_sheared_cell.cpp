// The sheared periodic cell (kernels/periodic_cell.hpp, host/dynamics/cell_control.hpp): stress
// control of sigma_12, mixed control, the re-mapping of a large tilt, the mirror symmetry of the
// shear stress and of the stiffness tensor, and the tensor against the engine's own response.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "host/elastic/moduli.hpp"
#include "host_setup.hpp"

namespace cohdem::test {
namespace {

// Cohesionless frictional disks, a dense packing: the shared start of the tests below.
const Scene& packing_scene() {
  static const Scene scene = scene_of(R"(
[material]
F0 = 0.0
[numerics]
dt_fraction = 0.1
local_damping = 0.3
[sample]
N = 100
phi = 0.36
seed = 11
[program]
P_over_KN = 1e-3
max_time = 2000
)");
  return scene;
}

double pressure() { return packing_scene().program.pressure; }

// The packing compressed isotropically to P and equilibrated (computed once).
const SystemState& packing() {
  static const SystemState state = [] {
    const Scene& scene = packing_scene();
    Simulation sim = stress_controlled(scene);
    sim.set_local_damping(scene.numerics.local_damping, scene.numerics.local_damping_settle_time);
    const RelaxResult r = sim.relax(criterion_for(scene, pressure(), true), 4000 * scene.inertial_time(), 100);
    EXPECT_TRUE(r.equilibrated) << r.last_check.failed();
    return sim.snapshot();
  }();
  return state;
}

// The isotropic control of the scene with sigma_12 imposed at `tau` as well.
CellControlSettings shear_stress_control(double tau) {
  CellControlSettings c = stress_control_for(packing_scene(), pressure(), packing().particles);
  c.control[kCell12] = CellControlSettings::Control::stress;
  c.stress[kCell12] = tau;
  return c;
}

Simulation simulation_from(const SystemState& state, const CellControlSettings& control) {
  Simulation sim(packing_scene(), state, true);
  sim.set_cell_control(control);
  sim.set_local_damping(packing_scene().numerics.local_damping);
  return sim;
}

double sigma12(const Simulation& sim) { return stress_component(sim.stress(), kCell12); }

// The packing held at sigma_12 = tau (computed once).
const SystemState& sheared_packing() {
  static const SystemState state = [] {
    const CellControlSettings control = shear_stress_control(0.05 * pressure());
    Simulation sim = simulation_from(packing(), control);
    const Scene& scene = packing_scene();
    const EquilibriumCriterion criterion(scene.equilibrium, scene.force_scale(pressure()), control, scene.grains.d_max);
    const RelaxResult r = sim.relax(criterion, 4000 * scene.inertial_time(), 100);
    EXPECT_TRUE(r.equilibrated) << r.last_check.failed();
    return sim.snapshot();
  }();
  return state;
}

TEST(ShearedCell, DenseStateHeldAtAShearStressConvergesToIt) {
  const double tau = 0.05 * pressure();
  const CellControlSettings control = shear_stress_control(tau);
  Simulation sim = simulation_from(packing(), control);
  const Scene& scene = packing_scene();
  const EquilibriumCriterion criterion(scene.equilibrium, scene.force_scale(pressure()), control, scene.grains.d_max);
  ASSERT_GT(std::abs(sigma12(sim) - tau), 10 * criterion.stress_tolerance());  // it starts away from tau
  const RelaxResult r = sim.relax(criterion, 4000 * scene.inertial_time(), 100);
  ASSERT_TRUE(r.equilibrated) << "failed: " << r.last_check.failed();
  EXPECT_NEAR(sigma12(sim), tau, criterion.stress_tolerance());
  for (int a = 0; a < 2; ++a) EXPECT_NEAR(sim.stress()[a][a], pressure(), criterion.stress_tolerance());
  // The cell sheared to carry tau: a tilt, in the direction of the imposed stress.
  EXPECT_GT(std::abs(sim.cell().tilt), 1e-6 * sim.cell().length[0]);
  // The measured sigma_12 is the symmetric part. The virial's own asymmetry, the moments of the
  // tangential forces about contact points off the middle of r, is of the order of the overlaps
  // (1e-3 a here) times tau.
  EXPECT_LT(std::abs(sim.stress()[0][1] - sim.stress()[1][0]), 1e-2 * tau);
}

TEST(ShearedCell, APrescribedShearRateIsFollowedExactlyWhileTheNormalStressesReachP) {
  CellControlSettings control = stress_control_for(packing_scene(), pressure(), packing().particles);
  const double rate = 0.01 / packing_scene().inertial_time();
  control.rate[kCell12] = rate;
  Simulation sim = simulation_from(packing(), control);
  const double t0 = sim.time();
  for (int k = 0; k < 2000; ++k) {
    sim.step();
    ASSERT_EQ(sim.cell().shear_rate, rate) << "step " << k;
  }
  // d tilt / dt = shear L2 + e1 tilt: with L1 nearly steady, tilt ~ rate t L2.
  const double strain = sim.cell().tilt / sim.cell().length[1];
  EXPECT_NEAR(strain / (rate * (sim.time() - t0)), 1.0, 2e-2);
  // Held at rate 0, the other components reach P while the tilt does not move.
  control.rate[kCell12] = 0.0;
  sim.set_cell_control(control);
  sim.step();
  // Held, the shear strain tilt / L1 stays (the tilt itself follows the stretch of L1).
  const double held = sim.cell().tilt / sim.cell().length[0];
  const Scene& scene = packing_scene();
  const EquilibriumCriterion criterion(scene.equilibrium, scene.force_scale(pressure()), control, scene.grains.d_max);
  const RelaxResult r = sim.relax(criterion, 4000 * scene.inertial_time(), 100);
  ASSERT_TRUE(r.equilibrated) << "failed: " << r.last_check.failed();
  EXPECT_NEAR(sim.cell().tilt / sim.cell().length[0], held, 1e-12 * std::abs(held));
  for (int a = 0; a < 2; ++a) EXPECT_NEAR(sim.stress()[a][a], pressure(), criterion.stress_tolerance());
}

// Disk k's reduced x in the frame of a cell re-mapped by `shift` lengths (DemCore::shift_images).
double remapped_x(const ParticleSnapshot& p, int k, int shift) { return fold_reduced(p.sx[k] + shift * p.sy[k]); }

TEST(ShearedCell, AShearPastTheRemappingTiltKeepsEveryContactAndItsHistory) {
  // A fast shear at P, from tilt 0 to past L1 / 2, in two cells: one re-mapped at L1 / 2, one let
  // go to 0.8 L1 (valid, its widths still far above the cutoff). They hold the same disks at the
  // same places with the same contacts, to rounding.
  CellControlSettings control = stress_control_for(packing_scene(), pressure(), packing().particles);
  control.rate[kCell12] = 2.0 / packing_scene().inertial_time();
  Simulation remapped = simulation_from(packing(), control), skewed = simulation_from(packing(), control);
  skewed.set_remap_tilt(0.8);
  int steps = 0;
  while (remapped.remaps() == 0) {
    remapped.step();
    skewed.step();
    ASSERT_LT(++steps, 200000) << "no re-mapping";
  }
  std::printf("re-mapped after %d steps at tilt %.4g L1\n", steps, remapped.cell().tilt / remapped.cell().length[0]);
  for (int k = 0; k < 20; ++k) {  // a few steps in the re-mapped cell
    remapped.step();
    skewed.step();
  }
  ASSERT_EQ(skewed.remaps(), 0);
  const SystemState a = remapped.snapshot(), b = skewed.snapshot();
  EXPECT_NEAR(a.cell.tilt, b.cell.tilt - b.cell.length[0], 1e-9 * b.cell.length[0]);
  EXPECT_LT(std::abs(a.cell.tilt), 0.5 * a.cell.length[0]);
  for (int k = 0; k < a.particles.size(); ++k) {
    const double dx = PeriodicCell::wrap_reduced(a.particles.sx[k] - remapped_x(b.particles, k, 1));
    const double dy = PeriodicCell::wrap_reduced(a.particles.sy[k] - b.particles.sy[k]);
    ASSERT_LT(std::hypot(dx, dy), 1e-9) << "disk " << k;
  }
  std::map<std::pair<int, int>, int> in_b;
  for (int q = 0; q < b.contacts.size(); ++q) in_b[{b.contacts.i[q], b.contacts.j[q]}] = q;
  int touching = 0;
  for (int q = 0; q < a.contacts.size(); ++q) {
    if (!(a.contacts.state[q] & kContact)) continue;
    ++touching;
    const auto found = in_b.find({a.contacts.i[q], a.contacts.j[q]});
    ASSERT_NE(found, in_b.end()) << "contact " << a.contacts.i[q] << "-" << a.contacts.j[q];
    const int p = found->second;
    EXPECT_EQ(a.contacts.state[q], b.contacts.state[p]);
    const double scale = std::abs(a.contacts.normal_force[q]) + 1e-12;
    EXPECT_NEAR(a.contacts.normal_force[q], b.contacts.normal_force[p], 1e-7 * scale);
    EXPECT_NEAR(a.contacts.tangential_force[q], b.contacts.tangential_force[p], 1e-7 * scale);
  }
  EXPECT_GT(touching, packing().particles.size());  // a dense packing: z > 2
  std::printf("%d contacts kept\n", touching);
  EXPECT_NEAR(sigma12(remapped), sigma12(skewed), 1e-7 * pressure());
}

// x -> -x: disks at -s_x, velocities, spins, tangential forces and rolling moments of the
// opposite sign, the opposite tilt.
SystemState mirrored(const SystemState& s) {
  SystemState m = s;
  for (int k = 0; k < m.particles.size(); ++k) {
    m.particles.sx[k] = fold_reduced(-s.particles.sx[k]);
    m.particles.vx[k] = -s.particles.vx[k];
    m.particles.omega[k] = -s.particles.omega[k];
    m.particles.theta[k] = -s.particles.theta[k];
  }
  for (int q = 0; q < m.contacts.size(); ++q) {
    m.contacts.tangential_force[q] = -s.contacts.tangential_force[q];
    m.contacts.rolling_moment[q] = -s.contacts.rolling_moment[q];
  }
  m.cell.tilt = -s.cell.tilt;
  m.cell.shear_rate = -s.cell.shear_rate;
  return m;
}

// The stress of a state as the contact kernel evaluates it from its history (nothing moved).
void evaluated_stress(const SystemState& state, double stress[2][2]) {
  const Scene& scene = packing_scene();
  DemCore core(scene.contact_params(),
               NeighborSettings{0.0, scene.numerics.skin * scene.grains.d_max, scene.grains.d_max});
  copy_to_device(state.particles, core.particles());
  core.set_contacts(state.contacts);
  const StepTotals t = core.evaluate(periodic_cell_of(state.cell));
  const double area = state.cell.length[0] * state.cell.length[1];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) stress[a][b] = t.virial[a][b] / area;
}

TEST(ShearedCell, AMirrorImageHasTheOppositeShearStressAndC16C26) {
  const SystemState& s = sheared_packing();
  double original[2][2], mirror[2][2];
  evaluated_stress(s, original);
  evaluated_stress(mirrored(s), mirror);
  const double tau = stress_component(original, kCell12);
  ASSERT_GT(std::abs(tau), 0.01 * pressure());
  EXPECT_NEAR(stress_component(mirror, kCell12), -tau, 1e-9 * pressure());
  for (int a = 0; a < 2; ++a) EXPECT_NEAR(mirror[a][a], original[a][a], 1e-9 * pressure());

  const ContactParams params = packing_scene().contact_params();
  const double zero = packing_scene().zero_force(pressure());
  const ModuliResult m = compute_moduli(elastic_network(s, params, zero), {});
  const ModuliResult n = compute_moduli(elastic_network(mirrored(s), params, zero), {});
  ASSERT_TRUE(m.stable && n.stable);
  const double scale = m.c11;
  EXPECT_GT(std::abs(m.c16) + std::abs(m.c26), 1e-4 * scale);  // a random packing is anisotropic
  EXPECT_NEAR(n.c16, -m.c16, 1e-9 * scale);
  EXPECT_NEAR(n.c26, -m.c26, 1e-9 * scale);
  for (const auto& [mine, theirs] : {std::pair{m.c11, n.c11}, {m.c22, n.c22}, {m.c12, n.c12}, {m.c66, n.c66}})
    EXPECT_NEAR(theirs, mine, 1e-9 * scale);
}

// The disks relaxed at a fixed cell (its components all at rate 0) to a tight balance: net
// forces and moments 1e-3 of the scene's tolerances, which leave the stress within 1e-3 of the
// increments measured below.
void relax_tightly(Simulation& sim) {
  const Scene& scene = packing_scene();
  EquilibriumSpec tight = scene.equilibrium;
  tight.force *= 1e-3;
  tight.moment *= 1e-3;
  sim.set_cell_control(CellControlSettings::fixed());
  const EquilibriumCriterion criterion(tight, scene.force_scale(pressure()), CellControlSettings::fixed(),
                                       scene.grains.d_max);
  const RelaxResult r = sim.relax(criterion, 2000 * scene.inertial_time(), 100);
  ASSERT_TRUE(r.equilibrated) << "failed: " << r.last_check.failed() << " after " << r.simulated_time;
}

TEST(ShearedCell, StiffnessTensorMatchesTheRelaxedStressUnderASmallShear) {
  // Friction out of the way, so that the response stays elastic as the matrix assumes; the
  // geometric terms of the static forces in, as the engine has them.
  Scene scene = packing_scene();
  scene.material.mu = 1e6;
  Simulation sim(scene, packing(), true);
  sim.set_local_damping(scene.numerics.local_damping);
  relax_tightly(sim);
  const SystemState before = sim.snapshot();
  ModuliOptions options;
  options.geometric = true;
  const ModuliResult m =
      compute_moduli(elastic_network(before, scene.contact_params(), scene.zero_force(pressure())), options);
  ASSERT_TRUE(m.stable) << m.failed_dof;

  // A shear strain gamma = tilt / L2 of 1e-6, applied over 100 steps, then relaxed.
  const double gamma = 1e-6, steps = 100;
  CellControlSettings shear = CellControlSettings::fixed();
  shear.rate[kCell12] = gamma / (steps * sim.dt());
  sim.set_cell_control(shear);
  for (int k = 0; k < steps; ++k) sim.step();
  relax_tightly(sim);
  const double applied = sim.cell().tilt / sim.cell().length[1];
  EXPECT_NEAR(applied / gamma, 1.0, 1e-9);
  // The engine's stress is compression positive, C the stiffness against extension: a strain
  // eps changes it by -C eps (moduli_result.hpp), here -C_c6 gamma for each component c.
  const double d11 = sim.stress()[0][0] - before.stress[0][0], d22 = sim.stress()[1][1] - before.stress[1][1];
  const double d12 = sigma12(sim) - stress_component(before.stress, kCell12);
  const double scale = m.c66 * gamma;
  std::printf("C66 %.6g C16 %.4g C26 %.4g (C11 %.6g); -dsigma/gamma: 12 %.6g 11 %.4g 22 %.4g\n", m.c66, m.c16, m.c26,
              m.c11, -d12 / gamma, -d11 / gamma, -d22 / gamma);
  EXPECT_NEAR(-d12 / scale, 1.0, 0.02) << "C66 " << m.c66;
  EXPECT_NEAR(-d11, m.c16 * gamma, 0.02 * scale) << "C16 " << m.c16;
  EXPECT_NEAR(-d22, m.c26 * gamma, 0.02 * scale) << "C26 " << m.c26;
}

}  // namespace
}  // namespace cohdem::test
