// The contact kernel against golden data (tests/golden/contact_law.txt): the law of MODEL.md
// section 3 evaluated independently, in 50-digit arithmetic, on a fixed configuration that covers
// every regime of the law. Both pair loops must give the golden states exactly and every pair
// output, per-disk sum (the gather), stress and static balance within the file's tolerances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "golden/contact_golden_file.hpp"
#include "kernels/integrator.hpp"
#include "kernels/pair_forces.hpp"
#include "kernels/snapshot.hpp"
#include "kernels/static_balance.hpp"

namespace cohdem::test {
namespace {

const std::vector<GoldenCase>& golden_cases() {
  static const std::vector<GoldenCase> cases = read_contact_golden(COHDEM_CONTACT_GOLDEN);
  return cases;
}

PeriodicCell cell_of(const GoldenCase& c) {
  PeriodicCell cell;
  for (int a = 0; a < 2; ++a) {
    cell.length[a] = c.length[a];
    cell.strain_rate[a] = c.rate[a];
  }
  return cell;
}

template <class View>
auto on_host(const View& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
}

// copy_to_device(ContactSnapshot) fills the first-index rows only (it carries history into a
// neighbor build, which adds the rest); the gather also walks the second-index rows. They are
// filled here as a build would: for each disk, the pairs where it is the second index, in order.
void fill_second_rows(const Contacts& contacts) {
  const auto j = on_host(contacts.second_index());
  auto offsets = Kokkos::create_mirror_view(contacts.second_offset());
  auto pairs = Kokkos::create_mirror_view(contacts.second_pairs());
  const int n = contacts.particle_count();
  for (int k = 0; k <= n; ++k) offsets(k) = 0;
  for (int p = 0; p < contacts.size(); ++p) ++offsets(j(p) + 1);
  for (int k = 0; k < n; ++k) offsets(k + 1) += offsets(k);
  std::vector<int> filled(n, 0);
  for (int p = 0; p < contacts.size(); ++p) pairs(offsets(j(p)) + filled[j(p)]++) = p;
  Kokkos::deep_copy(contacts.second_offset(), offsets);
  Kokkos::deep_copy(contacts.second_pairs(), pairs);
}

// What the kernels give for one golden case.
struct KernelResult {
  std::vector<GoldenPairOutput> pairs;  // tags left empty
  std::vector<GoldenDiskOutput> disks;  // total force and torque only (static parts zero)
  double stress[2][2] = {{0, 0}, {0, 0}};
  StaticBalance balance;
  double area = 1.0;
  int interacting = 0, touching = 0;
};

KernelResult run_kernels(const GoldenCase& c, PairLoop loop) {
  const ContactParams params = c.contact_params();
  const PeriodicCell cell = cell_of(c);
  const int n = int(c.disks.size());
  ParticleSnapshot ps;
  ps.resize(n);
  for (int k = 0; k < n; ++k) {
    const GoldenDisk& d = c.disks[k];
    ps.sx[k] = d.sx;
    ps.sy[k] = d.sy;
    ps.vx[k] = d.vx;
    ps.vy[k] = d.vy;
    ps.omega[k] = d.omega;
    ps.diameter[k] = d.diameter;
    ps.mass[k] = d.mass;
    ps.inertia[k] = d.inertia;
  }
  Particles particles;
  copy_to_device(ps, particles);
  // The velocity predicted at the end of the step lives only in the kinematics rows.
  auto kin = on_host(particles.kinematics());
  for (int k = 0; k < n; ++k) {
    kin(k, KinematicsColumn::kPredictedVx) = c.disks[k].pvx;
    kin(k, KinematicsColumn::kPredictedVy) = c.disks[k].pvy;
  }
  Kokkos::deep_copy(particles.kinematics(), kin);

  ContactSnapshot cs;
  for (const GoldenPair& p : c.pairs) {
    // The state is not read by the kernel: the history and geometry decide.
    const int q = cs.add_pair(p.i, p.j, kContact);
    cs.tangential_force[q] = p.f_t;
    cs.rolling_moment[q] = p.gamma;
  }
  Contacts contacts;
  copy_to_device(cs, n, contacts);
  fill_second_rows(contacts);
  compute_pair_constants(params, particles, contacts);
  PartialsView pair_partials("pair_partials", std::max(1, chunk_count(contacts.size())), kPairSlots);
  compute_pair_forces(params, particles, contacts, cell, c.dt, pair_partials, loop);
  // A kick of zero length: only the gather of the pair forces onto the disks and the virial.
  PartialsView disk_partials("disk_partials", std::max(1, chunk_count(n)), kParticleSlots);
  gather_and_kick(particles, contacts, 0.0, cell, 0.0, disk_partials);

  KernelResult r;
  const auto ft = on_host(contacts.tangential_force()), g = on_host(contacts.rolling_moment());
  const auto fn = on_host(contacts.normal_force());
  const auto state = on_host(contacts.state());
  const auto ti = on_host(contacts.torque_on_first()), tj = on_host(contacts.torque_on_second());
  const auto fp = on_host(contacts.pair_force()), rp = on_host(contacts.separation());
  for (int p = 0; p < contacts.size(); ++p) {
    r.pairs.push_back({int(state(p)), {}, fn(p), ft(p), g(p), fp(p, 0), fp(p, 1), ti(p), tj(p), rp(p, 0), rp(p, 1)});
  }
  const auto f = on_host(particles.force());
  const auto torque = on_host(particles.torque());
  for (int k = 0; k < n; ++k) r.disks.push_back({f(k, 0), f(k, 1), torque(k), 0.0, 0.0, 0.0});
  const std::vector<double> sums = combine_partials(disk_partials, std::vector<bool>(kParticleSlots, false));
  r.area = cell.area();
  r.stress[0][0] = sums[kVirialXX] / r.area;
  r.stress[0][1] = sums[kVirialXY] / r.area;
  r.stress[1][0] = sums[kVirialYX] / r.area;
  r.stress[1][1] = sums[kVirialYY] / r.area;
  r.balance = static_balance(particles, contacts);
  const std::vector<double> counts = combine_partials(pair_partials, std::vector<bool>(kPairSlots, false));
  r.interacting = int(counts[kInteracting]);
  r.touching = int(counts[kTouching]);
  return r;
}

// The regimes of a pair as the kernel's outputs show them, with what the golden inputs say of
// the history and the boundary: the file's tags must be exactly these.
std::set<std::string> regimes_shown(const GoldenCase& c, int p, const GoldenPairOutput& out) {
  const GoldenPair& pair = c.pairs[p];
  const GoldenDisk &a = c.disks[pair.i], &b = c.disks[pair.j];
  std::set<std::string> tags;
  if (out.state == kNoInteraction) tags.insert("out_of_reach");
  if (out.state == kDistant) tags.insert("distant");
  if (out.state & kContact) {
    tags.insert(out.state & kSliding ? "sliding" : "stick");
    if (out.state & kRollingLimit) tags.insert("rolling_limit");
    // Elasticity balances adhesion: the static normal force vanishes to rounding.
    const double f0 = c.param("f0");
    if (f0 > 0.0 && std::abs(out.f_n) <= 1e-7 * f0) tags.insert("rest_overlap");
  }
  const double dsx = b.sx - a.sx, dsy = b.sy - a.sy;
  const bool crosses = dsx >= 0.5 || dsx < -0.5 || dsy >= 0.5 || dsy < -0.5;
  if (out.state != kNoInteraction && crosses) tags.insert("periodic");
  const bool had_history = pair.f_t != 0.0 || pair.gamma != 0.0;
  if (had_history && !(out.state & kContact)) {
    tags.insert("opened");
    EXPECT_EQ(out.f_t, 0.0) << c.name << " pair " << p << ": an opened contact forgets its history";
    EXPECT_EQ(out.gamma, 0.0) << c.name << " pair " << p << ": an opened contact forgets its history";
  }
  return tags;
}

std::vector<std::string> required_regimes(const GoldenCase& c) {
  std::vector<std::string> r = {"out_of_reach", "stick", "sliding", "rolling_limit", "periodic", "opened"};
  if (c.param("f0") > 0.0) {
    r.push_back("distant");
    r.push_back("rest_overlap");
  }
  return r;
}

// The largest |computed - expected| / tolerance of each quantity, reported after the checks.
class Worst {
 public:
  void check(const std::string& what, const std::string& where, double got, double want, double tol) {
    EXPECT_NEAR(got, want, tol) << where << ", " << what;
    ratio_[what] = std::max(ratio_[what], std::abs(got - want) / tol);
  }
  void print(const std::string& title) const {
    std::cout << title << ": largest error / tolerance:";
    for (const auto& [what, r] : ratio_) std::cout << " " << what << " " << r;
    std::cout << "\n";
  }

 private:
  std::map<std::string, double> ratio_;
};

TEST(ContactGolden, EveryRegimeOccursAtLeastTwice) {
  const std::vector<GoldenCase>& cases = golden_cases();
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_GT(cases[0].param("f0"), 0.0);  // the default material, adhesive
  EXPECT_EQ(cases[1].param("f0"), 0.0);  // and without adhesion
  for (const GoldenCase& c : cases) {
    EXPECT_GT(c.param("mu_r"), 0.0) << c.name;
    EXPECT_GE(c.disks.size(), 30u) << c.name;
    EXPECT_NE(c.pairs.size() % 8, 0u) << c.name << ": a partial group of eight pairs at the end";
    std::map<std::string, int> count;
    for (const GoldenPairOutput& o : c.pair_outputs) {
      for (const std::string& tag : o.tags) ++count[tag];
    }
    for (const std::string& regime : required_regimes(c)) {
      EXPECT_GE(count[regime], 2) << c.name << ": regime " << regime;
    }
  }
}

class ContactGoldenLoop : public ::testing::TestWithParam<PairLoop> {};

TEST_P(ContactGoldenLoop, MatchesGoldenData) {
  const bool lanes = GetParam() == PairLoop::kBest && pair_lanes_available();
  for (const GoldenCase& c : golden_cases()) {
    SCOPED_TRACE(c.name);
    const KernelResult k = run_kernels(c, GetParam());
    Worst worst;
    int interacting = 0, touching = 0;
    for (int p = 0; p < int(c.pairs.size()); ++p) {
      const GoldenPairOutput &want = c.pair_outputs[p], &got = k.pairs[p];
      const std::string where = c.name + " pair " + std::to_string(p) + " (" + std::to_string(c.pairs[p].i) + ", " +
                                std::to_string(c.pairs[p].j) + ")";
      ASSERT_EQ(got.state, want.state) << where;
      const std::set<std::string> tags(want.tags.begin(), want.tags.end());
      EXPECT_EQ(regimes_shown(c, p, got), tags) << where;
      interacting += want.state != kNoInteraction;
      touching += (want.state & kContact) != 0;
      worst.check("f_n", where, got.f_n, want.f_n, c.tolerance("f_n"));
      worst.check("f_t", where, got.f_t, want.f_t, c.tolerance("f_t"));
      worst.check("gamma", where, got.gamma, want.gamma, c.tolerance("gamma"));
      worst.check("force", where + " x", got.fx, want.fx, c.tolerance("force"));
      worst.check("force", where + " y", got.fy, want.fy, c.tolerance("force"));
      worst.check("torque", where + " on i", got.torque_i, want.torque_i, c.tolerance("torque"));
      worst.check("torque", where + " on j", got.torque_j, want.torque_j, c.tolerance("torque"));
      worst.check("separation", where + " x", got.rx, want.rx, c.tolerance("separation"));
      worst.check("separation", where + " y", got.ry, want.ry, c.tolerance("separation"));
    }
    EXPECT_EQ(k.interacting, interacting);
    EXPECT_EQ(k.touching, touching);

    // The gather's per-disk sums, and what the static balance makes of the same pair arrays.
    const double tol_f = c.tolerance("disk_force"), tol_t = c.tolerance("disk_torque");
    double static_force = 0.0, static_moment = 0.0, dashpot_force = 0.0, dashpot_moment = 0.0;
    for (int d = 0; d < int(c.disks.size()); ++d) {
      const GoldenDiskOutput &want = c.disk_outputs[d], &got = k.disks[d];
      const std::string where = c.name + " disk " + std::to_string(d);
      worst.check("disk_force", where + " x", got.fx, want.fx, tol_f);
      worst.check("disk_force", where + " y", got.fy, want.fy, tol_f);
      worst.check("disk_torque", where, got.torque, want.torque, tol_t);
      static_force = std::max(static_force, std::hypot(want.static_fx, want.static_fy));
      static_moment = std::max(static_moment, std::abs(want.static_torque));
      dashpot_force = std::max(dashpot_force, std::hypot(want.fx - want.static_fx, want.fy - want.static_fy));
      dashpot_moment = std::max(dashpot_moment, std::abs(want.torque - want.static_torque));
    }
    // Norms of two components each within the tolerance: within twice that.
    worst.check("static_balance", "largest static force", k.balance.max_force, static_force, 2.0 * tol_f);
    worst.check("static_balance", "largest static moment", k.balance.max_moment, static_moment, tol_t);
    worst.check("static_balance", "largest dashpot force", k.balance.max_dashpot_force, dashpot_force, 2.0 * tol_f);
    worst.check("static_balance", "largest dashpot moment", k.balance.max_dashpot_moment, dashpot_moment, tol_t);
    EXPECT_GT(dashpot_force, 0.0);  // the normal dashpot acts in this step
    const double tol_s = c.tolerance("stress");
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) {
        const std::string where = "component " + std::to_string(a) + std::to_string(b);
        worst.check("stress", where, k.stress[a][b], c.stress[a][b], tol_s);
        worst.check("stress", "static " + where, k.balance.virial[a][b] / k.area, c.static_stress[a][b], tol_s);
      }
    }
    worst.print(c.name + (lanes ? " (AVX-512 loop)" : " (scalar loop)"));
  }
}

INSTANTIATE_TEST_SUITE_P(BothLoops, ContactGoldenLoop, ::testing::Values(PairLoop::kScalar, PairLoop::kBest),
                         [](const ::testing::TestParamInfo<PairLoop>& info) {
                           return std::string(info.param == PairLoop::kScalar ? "Scalar" : "Best");
                         });

}  // namespace
}  // namespace cohdem::test
