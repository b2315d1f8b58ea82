// The time-step stability estimate (docs/SCENES.md, "Time step and stability") against the
// integrator: a bonded pair of the lightest disks oscillates about its equilibrium overlap, and
// the oscillation must decay just below the estimate's single-contact normal bound and grow
// just above it. The normal dashpot reads the velocity predicted at the end of the step
// (docs/NUMERICS.md), which makes the damped bound 2 (sqrt(1 + 4 zeta^2) - 2 zeta) / omega, far
// below the 2 (sqrt(1 + zeta^2) - zeta) / omega of a dashpot fed half-step velocities.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "disk_setup.hpp"
#include "host/scene/scene.hpp"

namespace cohdem::test {
namespace {

enum class Mode { normal, tangential };

// A cohesive pair of unit disks bonded at its equilibrium overlap F0/K_N, perturbed in one mode
// (the normal overlap by 1e-7, or the slip rate by 2e-4): the largest deviation over the last
// 200 of `steps` steps relative to the perturbation, or the first above 10 (growing: stopped
// before the contact breaks or slides).
double amplitude_after(const ContactParams& p, Mode mode, double dt_fraction, int steps) {
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(10.0);
  const double h_eq = -p.f0 / p.k_n, push = 1e-7, slip = 2e-4;
  if (mode == Mode::normal) {
    place(core, {{4.0, 5.0, 1.0, 1.0}, {5.0 + h_eq - push, 5.0, 1.0, 1.0}}, cell);
  } else {
    place(core, {{4.0, 5.0, 1.0, 1.0, 0.0, -0.5 * slip}, {5.0 + h_eq, 5.0, 1.0, 1.0, 0.0, 0.5 * slip}}, cell);
  }
  core.evaluate(cell);
  const double dt = dt_fraction * std::sqrt(1.0 / p.k_n);  // m_min = 1
  double largest = 0.0;
  for (int k = 0; k < steps; ++k) {
    core.step(dt, cell, cell);
    double deviation = 0.0;
    if (mode == Mode::normal) {
      double rx, ry;
      separation(core, cell, rx, ry);
      deviation = std::abs(std::hypot(rx, ry) - 1.0 - h_eq) / push;
    } else {  // contact-point slip rate along t = y (radius 1/2)
      const ParticleSnapshot s = copy_to_host(core.particles());
      deviation = std::abs(s.vy[1] - s.vy[0] - 0.5 * (s.omega[0] + s.omega[1])) / slip;
    }
    if (deviation > 10.0) return deviation;
    if (k >= steps - 200) largest = std::max(largest, deviation);
  }
  return largest;
}

// The estimate of unit disks times sqrt(3): the bound of one contact (the estimate divides it
// by sqrt(3) for the ~6 contacts of a disk).
double single_contact_bound(const MaterialSpec& material) {
  GrainsSpec grains;
  grains.d_min = grains.d_max;
  return stable_dt_fraction(material, grains) * std::sqrt(3.0);
}

void expect_sharp(const MaterialSpec& material, Mode mode) {
  const Scene scene = [&] {
    Scene s;
    s.material = material;
    s.grains.d_min = s.grains.d_max;
    return s;
  }();
  const double bound = single_contact_bound(material);
  EXPECT_LT(amplitude_after(scene.contact_params(), mode, 0.95 * bound, 1000), 1.0) << "dt_fraction " << 0.95 * bound;
  EXPECT_GT(amplitude_after(scene.contact_params(), mode, 1.05 * bound, 1000), 10.0) << "dt_fraction " << 1.05 * bound;
}

// e_N = 0.015: the damped normal mode is the limit.
TEST(StabilityEstimate, NormalBoundIsTheIntegratorsCriticalStep) { expect_sharp(MaterialSpec{}, Mode::normal); }

// Elastic normal contacts (e_N = 1) and the strongest tangential dashpot: the tangential mode is
// the limit.
TEST(StabilityEstimate, DampedTangentialBoundIsTheIntegratorsCriticalStep) {
  MaterialSpec material;
  material.e_n = 1.0;
  material.tangential_damping = 1.0;
  expect_sharp(material, Mode::tangential);
}

TEST(StabilityEstimate, DefaultMaterialValue) {
  const double zeta = zeta_of(0.015);
  EXPECT_DOUBLE_EQ(stable_dt_fraction(MaterialSpec{}, GrainsSpec{}),
                   2.0 * (std::sqrt(1.0 + 4.0 * zeta * zeta) - 2.0 * zeta) / std::sqrt(2.0) / std::sqrt(3.0));
  EXPECT_NEAR(stable_dt_fraction(MaterialSpec{}, GrainsSpec{}), 0.2340, 1e-4);
}

}  // namespace
}  // namespace cohdem::test
