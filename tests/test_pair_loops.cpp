// The AVX-512 pair loop against the scalar one: the same law on the same candidate pairs, for
// every feature set of the contact law, gives the same states and the same forces up to the
// rounding of fused multiply-adds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "kernels/pair_forces.hpp"
#include "kernels/snapshot.hpp"

namespace cohdem::test {
namespace {

struct LoopCase {
  bool adhesion, rolling, dashpots;
};

std::string name_of(const ::testing::TestParamInfo<LoopCase>& info) {
  const LoopCase& c = info.param;
  return std::string(c.adhesion ? "Adhesion" : "NoAdhesion") + (c.rolling ? "Rolling" : "NoRolling") +
         (c.dashpots ? "Dashpots" : "");
}

// A strained cell of jittered, overlapping, moving disks; every pair within 1.5 diameters is a
// candidate (many out of reach), with random history around the Coulomb and rolling limits.
struct PairSystem {
  ContactParams params;
  PeriodicCell cell;
  ParticleSnapshot particles;
  ContactSnapshot contacts;
};

PairSystem pair_system(const LoopCase& c) {
  PairSystem s;
  s.params.f0 = c.adhesion ? 1.0 : 0.0;
  s.params.d0 = 0.02;
  s.params.mu_r = c.rolling ? 0.01 : 0.0;
  s.params.zeta_t = c.dashpots ? 0.3 : 0.0;
  s.params.zeta_r = c.dashpots && c.rolling ? 0.2 : 0.0;
  const int side = 13;
  const double spacing = 0.74;
  s.cell.length[0] = side * spacing;
  s.cell.length[1] = side * spacing * 1.01;
  s.cell.strain_rate[0] = -2e-3;
  s.cell.strain_rate[1] = 1e-3;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = side * side;
  s.particles.resize(n);
  for (int k = 0; k < n; ++k) {
    const double d = 0.6 + 0.15 * (u(rng) + 1.0);
    s.particles.sx[k] = fold_reduced(((k % side) + 0.5 + 0.1 * u(rng)) / side);
    s.particles.sy[k] = fold_reduced(((k / side) + 0.5 + 0.1 * u(rng)) / side);
    s.particles.vx[k] = u(rng);
    s.particles.vy[k] = u(rng);
    s.particles.omega[k] = u(rng);
    s.particles.diameter[k] = d;
    s.particles.mass[k] = d * d;
    s.particles.inertia[k] = d * d * d * d / 8.0;
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      double rx, ry;
      s.cell.separation(s.particles.sx[i], s.particles.sy[i], s.particles.sx[j], s.particles.sy[j], rx, ry);
      if (rx * rx + ry * ry > 1.5 * 1.5) continue;
      const double overlap =
          std::max(0.0, 0.5 * (s.particles.diameter[i] + s.particles.diameter[j]) - std::sqrt(rx * rx + ry * ry));
      const double f_limit = s.params.k_n * overlap;
      const int q = s.contacts.add_pair(i, j, kContact);
      s.contacts.tangential_force[q] = 1.2 * s.params.mu * f_limit * u(rng);
      s.contacts.rolling_moment[q] = 1.2 * s.params.mu_r * f_limit * u(rng);
    }
  }
  return s;
}

struct Outputs {
  Kokkos::View<double**, Kokkos::HostSpace> values;  // one column per per-pair output
  Kokkos::View<unsigned char*, Kokkos::HostSpace> state;
  int interacting = 0, touching = 0;
};

Outputs evaluate(const PairSystem& s, PairLoop loop) {
  Particles particles;
  copy_to_device(s.particles, particles);
  // A predicted velocity unlike the half-step one, so that the dashpot sees its own column.
  auto kin = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particles.kinematics());
  for (int k = 0; k < particles.size(); ++k) {
    kin(k, KinematicsColumn::kPredictedVx) = 0.5 * kin(k, KinematicsColumn::kVy);
    kin(k, KinematicsColumn::kPredictedVy) = -0.7 * kin(k, KinematicsColumn::kVx);
  }
  Kokkos::deep_copy(particles.kinematics(), kin);
  Contacts contacts;
  copy_to_device(s.contacts, particles.size(), contacts);
  compute_pair_constants(s.params, particles, contacts);
  PartialsView partials("partials", chunk_count(contacts.size()), kPairSlots);
  compute_pair_forces(s.params, particles, contacts, s.cell, 1e-3, partials, loop);
  const auto h = [](auto view) { return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view); };
  const auto ft = h(contacts.tangential_force()), g = h(contacts.rolling_moment()), fn = h(contacts.normal_force());
  const auto ti = h(contacts.torque_on_first()), tj = h(contacts.torque_on_second());
  const auto fp = h(contacts.pair_force()), rp = h(contacts.separation());
  Outputs out;
  out.values = Kokkos::View<double**, Kokkos::HostSpace>("values", contacts.size(), 9);
  for (int p = 0; p < contacts.size(); ++p) {
    const double row[9] = {ft(p), g(p), fn(p), ti(p), tj(p), fp(p, 0), fp(p, 1), rp(p, 0), rp(p, 1)};
    for (int c = 0; c < 9; ++c) out.values(p, c) = row[c];
  }
  out.state = h(contacts.state());
  const auto part = h(partials);
  for (int r = 0; r < int(part.extent(0)); ++r) {
    out.interacting += int(part(r, kInteracting));
    out.touching += int(part(r, kTouching));
  }
  return out;
}

class PairLoops : public ::testing::TestWithParam<LoopCase> {};

TEST_P(PairLoops, LanesMatchScalar) {
  if (!pair_lanes_available()) GTEST_SKIP() << "this build has no AVX-512 pair loop";
  const PairSystem s = pair_system(GetParam());
  const Outputs scalar = evaluate(s, PairLoop::kScalar), lanes = evaluate(s, PairLoop::kBest);
  const int n_pairs = int(scalar.state.extent(0));
  ASSERT_GT(n_pairs, 500);
  ASSERT_NE(n_pairs % 8, 0);  // a partial group of lanes at the end
  // The system has pairs out of reach, distant (with adhesion), touching, sliding and rolling.
  EXPECT_LT(scalar.interacting, n_pairs / 2);
  EXPECT_GT(scalar.touching, 100);
  int sliding = 0, rolling = 0, distant = 0;
  for (int p = 0; p < n_pairs; ++p) {
    ASSERT_EQ(int(scalar.state(p)), int(lanes.state(p))) << "pair " << p;
    sliding += (scalar.state(p) & kSliding) ? 1 : 0;
    rolling += (scalar.state(p) & kRollingLimit) ? 1 : 0;
    distant += scalar.state(p) == kDistant ? 1 : 0;
  }
  EXPECT_GT(sliding, 10);
  if (GetParam().adhesion) {
    EXPECT_GT(distant, 0);
  }
  if (GetParam().rolling) {
    EXPECT_GT(rolling, 10);
  }
  EXPECT_EQ(scalar.interacting, lanes.interacting);
  EXPECT_EQ(scalar.touching, lanes.touching);
  for (int c = 0; c < 9; ++c) {
    double scale = 0.0;
    for (int p = 0; p < n_pairs; ++p) scale = std::max(scale, std::abs(scalar.values(p, c)));
    const bool rolling_column = c == 1;
    if (!rolling_column || GetParam().rolling) {
      ASSERT_GT(scale, 0.0) << "column " << c;
    }
    for (int p = 0; p < n_pairs; ++p) {
      ASSERT_NEAR(scalar.values(p, c), lanes.values(p, c), 1e-12 * scale) << "pair " << p << ", column " << c;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllFeatures, PairLoops,
                         ::testing::Values(LoopCase{false, false, false}, LoopCase{false, true, false},
                                           LoopCase{true, false, false}, LoopCase{true, true, false},
                                           LoopCase{false, true, true}, LoopCase{true, true, true}),
                         name_of);

}  // namespace
}  // namespace cohdem::test
