// The contact law under prescribed kinematics: Coulomb and rolling thresholds, stress tensor,
// affine relative velocity in a deforming cell.
#include <gtest/gtest.h>

#include <cmath>

#include "disk_setup.hpp"
#include "kernels/contact_law.hpp"

namespace cohdem::test {
namespace {

ContactSnapshot contacts_of(const DemCore& core) { return copy_to_host(core.contacts()); }

TEST(ContactLaw, ModelStructPieces) {
  ContactLaw<true, true> law{ContactParams{}};
  law.p.mu_r = 0.005;
  EXPECT_DOUBLE_EQ(law.elastic(-1e-5), 1.0);
  EXPECT_DOUBLE_EQ(law.elastic(1e-5), 0.0);
  EXPECT_DOUBLE_EQ(law.attraction(-1e-6), -1.0);
  EXPECT_DOUBLE_EQ(law.attraction(0.5e-3), -0.5);
  EXPECT_DOUBLE_EQ(law.attraction(1e-3), 0.0);
  ContactLaw<false, false> lean{ContactParams{}};
  EXPECT_EQ(lean.attraction(-1e-6), 0.0);
  EXPECT_EQ(lean.range(), 0.0);
  bool limit = true;
  EXPECT_EQ(lean.rolling_moment(0.0, 1.0, 1.0, &limit), 0.0);
  EXPECT_FALSE(limit);
}

// Disk 1 at the equilibrium overlap of disk 0, moved tangentially at a constant speed: F_T grows
// as -K_T times the slip until mu F0, then slides.
TEST(ContactLaw, TangentialForceReachesMuF0ThenSlides) {
  ContactParams p;
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(10.0);
  const double h0 = p.f0 / p.k_n;
  const double dt = 1e-4, u = 1.1e-3;  // slip increment u dt per evaluation
  double x1 = 5.0 + 1.0 - h0;
  const int steps_to_limit = int(p.mu * p.f0 / (p.k_t * u * dt));  // = 45
  for (int k = 1; k <= 2 * steps_to_limit; ++k) {
    place(core, {{5.0, 5.0, 1.0, 1.0}, {x1, 5.0, 1.0, 1.0, 0.0, u}}, cell);
    if (k > 1) core.set_contacts(contacts_of(core));
    core.evaluate(cell, dt);
    const ContactSnapshot c = contacts_of(core);
    ASSERT_EQ(c.size(), 1);
    EXPECT_NEAR(c.normal_force[0], 0.0, 1e-9);  // elastic part balances adhesion
    const double expected = -std::min(k * p.k_t * u * dt, p.mu * p.f0);
    EXPECT_NEAR(c.tangential_force[0], expected, 1e-9) << "step " << k;
    EXPECT_EQ(bool(c.state[0] & kSliding), k > steps_to_limit) << "step " << k;
  }
}

TEST(ContactLaw, RollingMomentReachesMuRF0ThenRolls) {
  ContactParams p;
  p.mu_r = 0.005;
  p.k_r = 1e-4 * p.k_n;
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(10.0);
  const double h0 = p.f0 / p.k_n;
  const double dt = 1e-4, w = 0.11;  // omega_0 - omega_1 = w
  const double bound = p.mu_r * p.f0;
  const int steps_to_limit = int(bound / (p.k_r * w * dt));  // = 45
  for (int k = 1; k <= 2 * steps_to_limit; ++k) {
    // Opposite spins of equal disks roll without slip at the contact point.
    place(core, {{5.0, 5.0, 1.0, 1.0, 0, 0, 0.5 * w}, {6.0 - h0, 5.0, 1.0, 1.0, 0, 0, -0.5 * w}}, cell);
    if (k > 1) core.set_contacts(contacts_of(core));
    core.evaluate(cell, dt);
    const ContactSnapshot c = contacts_of(core);
    ASSERT_EQ(c.size(), 1);
    EXPECT_NEAR(c.tangential_force[0], 0.0, 1e-12);
    EXPECT_NEAR(c.rolling_moment[0], -std::min(k * p.k_r * w * dt, bound), 1e-12) << "step " << k;
    EXPECT_EQ(bool(c.state[0] & kRollingLimit), k > steps_to_limit) << "step " << k;
  }
  // The moment acts on disk 0 and its opposite on disk 1.
  const ParticleSnapshot s = copy_to_host(core.particles());
  EXPECT_NEAR(s.torque[0], -bound, 1e-12);
  EXPECT_NEAR(s.torque[1], +bound, 1e-12);
}

// Stress of three overlapping disks at rest against a hand computation.
TEST(ContactLaw, StressTensorOfThreeDisks) {
  ContactParams p;
  DemCore core(p, neighbors_for(p));
  PeriodicCell cell;
  cell.length[0] = 7.0;
  cell.length[1] = 6.0;
  const std::vector<Disk> disks = {{1.0, 1.0, 1.0, 1.0}, {1.9, 1.2, 0.9, 0.81}, {1.35, 1.7, 0.7, 0.49}};
  place(core, disks, cell);
  const StepTotals t = core.evaluate(cell);
  double sigma[2][2] = {{0, 0}, {0, 0}};
  int contacts = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      const double rx = disks[j].x - disks[i].x, ry = disks[j].y - disks[i].y;
      const double dist = std::hypot(rx, ry);
      const double h = dist - 0.5 * (disks[i].d + disks[j].d);
      if (h >= 0) continue;
      ++contacts;
      const double fn = -p.k_n * h - p.f0;  // at rest: elastic + adhesion
      const double r[2] = {rx, ry}, f[2] = {fn * rx / dist, fn * ry / dist};
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) sigma[a][b] += f[a] * r[b] / cell.area();
    }
  }
  ASSERT_EQ(contacts, 3);
  EXPECT_EQ(t.touching, 3);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      EXPECT_NEAR(t.virial[a][b] / cell.area(), sigma[a][b], 1e-9 * std::abs(sigma[0][0])) << a << b;
  EXPECT_GT(sigma[0][0], 0.0);  // compression positive
}

// Two touching disks at rest relative to the affine flow of a cell compressed at a fixed strain
// rate: the dashpot and the tangential increment see the affine relative velocity.
TEST(ContactLaw, AffineRelativeVelocityInCompressedCell) {
  ContactParams p;
  p.f0 = 0.0;
  DemCore core(p, neighbors_for(p));
  PeriodicCell cell = square_cell(10.0);
  cell.strain_rate[0] = -0.02;
  cell.strain_rate[1] = -0.01;
  const double theta = 0.6, dist = 1.0 - 2e-5;
  const double nx = std::cos(theta), ny = std::sin(theta);
  place(core, {{5.0, 5.0, 1.0, 1.0}, {5.0 + dist * nx, 5.0 + dist * ny, 1.0, 1.0}}, cell);
  const double dt = 1e-4;
  const StepTotals t = core.evaluate(cell, dt);
  ASSERT_EQ(t.touching, 1);
  const ContactSnapshot c = contacts_of(core);
  const double ux = cell.strain_rate[0] * dist * nx, uy = cell.strain_rate[1] * dist * ny;
  const double h_rate = ux * nx + uy * ny;      // < 0: approaching
  const double slip_rate = ux * -ny + uy * nx;  // along t
  const double alpha = 2.0 * p.zeta * std::sqrt(0.5 * p.k_n);
  // The stored normal force is the static one; the dashpot acts in the force on the disks.
  EXPECT_NEAR(c.normal_force[0], p.k_n * 2e-5, 1e-9);
  const ParticleSnapshot disks = copy_to_host(core.particles());
  EXPECT_NEAR(disks.fx[1] * nx + disks.fy[1] * ny, p.k_n * 2e-5 - alpha * h_rate, 1e-9);
  EXPECT_GT(-alpha * h_rate, 0.0);
  EXPECT_NEAR(c.tangential_force[0], -p.k_t * slip_rate * dt, 1e-12);
  EXPECT_NE(slip_rate, 0.0);
}

}  // namespace
}  // namespace cohdem::test
