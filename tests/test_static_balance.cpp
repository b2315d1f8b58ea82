// The balance of the static forces (kernels/static_balance.hpp) on hand-built pairs: the normal
// dashpot and the optional tangential and rolling dashpots are measured apart from the static
// forces, and the virial of the static forces is the model's stress formula without the dashpots.
#include <gtest/gtest.h>

#include <cmath>

#include "disk_setup.hpp"

namespace cohdem::test {
namespace {

// Two unit disks along x, overlapping by `overlap`, separating at relative normal velocity `v`.
struct SeparatingPair {
  ContactParams p;
  PeriodicCell cell = square_cell(10.0);
  double overlap, v;
};

StaticBalance balance_of(const SeparatingPair& s, StepTotals* totals = nullptr) {
  DemCore core(s.p, neighbors_for(s.p));
  const double dist = 1.0 - s.overlap;
  place(core, {{5.0, 5.0, 1.0, 1.0, -0.5 * s.v, 0.0}, {5.0 + dist, 5.0, 1.0, 1.0, 0.5 * s.v, 0.0}}, s.cell);
  const StepTotals t = core.evaluate(s.cell);
  if (totals) *totals = t;
  return core.static_balance();
}

TEST(StaticBalance, NormalDashpotMeasuredApartFromTheStaticForce) {
  SeparatingPair s;
  s.overlap = 3e-5;
  s.v = 2e-4;
  StepTotals totals;
  const StaticBalance b = balance_of(s, &totals);
  const double f_static = s.p.k_n * s.overlap - s.p.f0;            // elastic + adhesion, repulsive
  const double alpha = 2.0 * s.p.zeta * std::sqrt(0.5 * s.p.k_n);  // unit masses: m_ij = 1/2
  const double f_dashpot = alpha * s.v;                            // -alpha dh/dt, attractive
  EXPECT_NEAR(b.max_force, std::abs(f_static), 1e-9);
  EXPECT_NEAR(b.max_dashpot_force, f_dashpot, 1e-9);
  EXPECT_NEAR(totals.max_force, std::abs(f_static - f_dashpot), 1e-9);
  EXPECT_EQ(b.max_moment, 0.0);
  EXPECT_EQ(b.max_dashpot_moment, 0.0);
  // Static virial: F_ij r_ij with r along x (compression positive).
  EXPECT_NEAR(b.virial[0][0], f_static * (1.0 - s.overlap), 1e-9);
  EXPECT_EQ(b.virial[1][1], 0.0);
  EXPECT_NEAR(totals.virial[0][0], (f_static - f_dashpot) * (1.0 - s.overlap), 1e-9);
}

TEST(StaticBalance, DistantAttractionIsStatic) {
  SeparatingPair s;
  s.overlap = -0.5 * s.p.d0;  // a gap of D0 / 2
  s.v = 1e-3;
  const StaticBalance b = balance_of(s);
  EXPECT_NEAR(b.max_force, 0.5 * s.p.f0, 1e-12);
  EXPECT_EQ(b.max_dashpot_force, 0.0);  // no dashpot out of contact
}

// Two disks spinning opposite ways do not slip on each other but turn relative to each other:
// the rolling dashpot's moment is measured apart from the spring's.
TEST(StaticBalance, RollingDashpotMeasuredApartFromTheSpring) {
  ContactParams p;
  p.mu_r = 0.005;
  p.zeta_r = 0.3;
  DemCore core(p, neighbors_for(p));
  const PeriodicCell cell = square_cell(10.0);
  const double omega = 1e-3, gamma = 2e-4;  // gamma below the bound mu_R F_N^e = 5e-3
  place_counter_rotating_pair(core, cell, omega, gamma);
  core.evaluate(cell);
  const StaticBalance b = core.static_balance();
  const double inertia = 1.0 / 8.0;
  const double alpha_r = 2.0 * p.zeta_r * std::sqrt(0.5 * inertia * p.k_r);
  EXPECT_NEAR(b.max_moment, gamma, 1e-15);
  EXPECT_NEAR(b.max_dashpot_moment, alpha_r * 2.0 * omega, 1e-12);
  EXPECT_NEAR(b.max_force, 0.0, 1e-9);
}

}  // namespace
}  // namespace cohdem::test
