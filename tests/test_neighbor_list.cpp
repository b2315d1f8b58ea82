// The cell-list Verlet list against brute force, in square, strained and small cells, and the
// carrying of contact history across rebuilds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "disk_setup.hpp"

namespace cohdem::test {
namespace {

std::vector<Disk> random_disks(int n, double side_x, double side_y, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Disk> disks;
  for (int k = 0; k < n; ++k) {
    const double d = 0.5 + 0.5 * u(rng);
    disks.push_back({side_x * u(rng), side_y * u(rng), d, d * d});
  }
  return disks;
}

std::vector<std::pair<int, int>> pairs_of(const Contacts& c) {
  auto i = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.first_index());
  auto j = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.second_index());
  std::vector<std::pair<int, int>> out;
  for (int p = 0; p < c.size(); ++p) out.emplace_back(i(p), j(p));
  return out;
}

void expect_rows_consistent(const Contacts& c) {
  auto i = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.first_index());
  auto j = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.second_index());
  auto fo = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.first_offset());
  auto so = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.second_offset());
  auto sp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.second_pairs());
  for (int k = 0; k < c.particle_count(); ++k) {
    for (int p = fo(k); p < fo(k + 1); ++p) ASSERT_EQ(i(p), k);
    for (int q = so(k); q < so(k + 1); ++q) {
      ASSERT_EQ(j(sp(q)), k);
      if (q > so(k)) {
        ASSERT_LT(sp(q - 1), sp(q));
      }
    }
  }
  ASSERT_EQ(fo(c.particle_count()), c.size());
  ASSERT_EQ(so(c.particle_count()), c.size());
}

struct CellCase {
  double lx, ly, range, skin;
  double tilt = 0.0;  // h_12 of a sheared cell
};

// Pairs i < j whose gap is below `cutoff` at their nearest image, searched over the 9 images
// r + m h_1 + n h_2, |m|, |n| <= 3, with real coordinates (independent of the reduced-coordinate
// wrap; enough images for a tilt up to twice L1).
std::vector<std::pair<int, int>> pairs_by_images(const Particles& particles, const PeriodicCell& cell, double cutoff) {
  const ParticleSnapshot p = copy_to_host(particles);
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < p.size(); ++i) {
    for (int j = i + 1; j < p.size(); ++j) {
      const double dsx = p.sx[j] - p.sx[i], dsy = p.sy[j] - p.sy[i];
      double best = INFINITY;
      for (int m = -3; m <= 3; ++m) {
        for (int n = -3; n <= 3; ++n) {
          const double rx = cell.length[0] * (dsx + m) + cell.tilt * (dsy + n), ry = cell.length[1] * (dsy + n);
          best = std::min(best, std::hypot(rx, ry));
        }
      }
      if (best - 0.5 * (p.diameter[i] + p.diameter[j]) < cutoff) out.emplace_back(i, j);
    }
  }
  return out;
}

class NeighborVsBruteForce : public ::testing::TestWithParam<CellCase> {};

TEST_P(NeighborVsBruteForce, SamePairsSorted) {
  const CellCase cc = GetParam();
  PeriodicCell cell;
  cell.length[0] = cc.lx;
  cell.length[1] = cc.ly;
  cell.tilt = cc.tilt;
  const int n = int(0.7 * cc.lx * cc.ly / (M_PI * 0.6 * 0.6 / 4.0) * 0.6);
  DemCore core(ContactParams{}, NeighborSettings{cc.range, cc.skin, 1.0});
  place(core, random_disks(n, cc.lx, cc.ly, 7), cell);
  NeighborList list(NeighborSettings{cc.range, cc.skin, 1.0});
  Contacts fast, slow, none;
  list.build(core.particles(), cell, none, fast);
  build_pairs_brute_force(core.particles(), cell, cc.range + cc.skin, slow);
  EXPECT_GT(slow.size(), 0);
  EXPECT_EQ(pairs_of(fast), pairs_of(slow));
  EXPECT_EQ(pairs_of(fast), pairs_by_images(core.particles(), cell, cc.range + cc.skin));
  expect_rows_consistent(fast);
}

INSTANTIATE_TEST_SUITE_P(Cells, NeighborVsBruteForce,
                         ::testing::Values(CellCase{20.0, 20.0, 0.001, 0.1}, CellCase{31.0, 13.0, 0.0, 0.2},
                                           CellCase{2.5, 40.0, 0.001, 0.1}, CellCase{4.5, 4.5, 0.0, 0.5},
                                           // sheared: the re-mapping's limit, the opposite sign, a
                                           // skewed cell whose widths are near twice the cutoff
                                           CellCase{20.0, 20.0, 0.001, 0.1, 10.0}, CellCase{31.0, 13.0, 0.0, 0.2, -9.0},
                                           CellCase{6.0, 18.0, 0.001, 0.1, 12.0},
                                           CellCase{8.0, 4.0, 0.001, 0.1, 8.0}));

TEST(NeighborList, CellTooSmallIsRefused) {
  DemCore core(ContactParams{}, NeighborSettings{});
  const PeriodicCell cell = square_cell(2.0);
  place(core, random_disks(3, 2.0, 2.0, 1), cell);
  NeighborList list;
  Contacts out, none;
  EXPECT_THROW(list.build(core.particles(), cell, none, out), CellTooSmall);
}

// A NaN or infinite position (a run gone wrong) is binned at an edge, not outside the grid: the
// build lists no pair of that disk and every pair of the others, so that the NaN reaches the
// finite watchdog instead of crashing the build.
TEST(NeighborList, NonFinitePositionsStayInsideTheGrid) {
  const PeriodicCell cell = square_cell(20.0);
  DemCore core(ContactParams{}, NeighborSettings{});
  place(core, random_disks(300, 20.0, 20.0, 11), cell);
  ParticleSnapshot p = copy_to_host(core.particles());
  p.sx[5] = std::nan("");
  p.sy[9] = std::numeric_limits<double>::infinity();
  p.sx[12] = -std::numeric_limits<double>::infinity();
  copy_to_device(p, core.particles());
  NeighborList list;
  Contacts fast, slow, none;
  list.build(core.particles(), cell, none, fast);
  build_pairs_brute_force(core.particles(), cell, 0.1, slow);
  EXPECT_GT(slow.size(), 0);
  EXPECT_EQ(pairs_of(fast), pairs_of(slow));
  for (const auto& [i, j] : pairs_of(fast))
    for (int bad : {5, 9, 12}) EXPECT_TRUE(i != bad && j != bad) << i << "-" << j;
}

// Through a long run with cell deformation, the list always holds every interacting pair: the
// forces equal those of a fresh brute-force list at every check.
TEST(NeighborList, RebuildCriterionCoversMotionAndStrain) {
  ContactParams p;
  p.zeta = 0.0;
  const double side = 14.0;
  std::vector<Disk> disks = random_disks(150, side, side, 3);
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 0.3);
  for (Disk& d : disks) {
    d.vx = g(rng);
    d.vy = g(rng);
  }
  DemCore core(p, NeighborSettings{p.d0, 0.05, 1.0});
  PeriodicCell cell = square_cell(side);
  place(core, disks, cell);
  core.evaluate(cell);
  int checks = 0;
  for (int k = 0; k < 3000; ++k) {
    PeriodicCell mid = cell, after = cell;
    const double rate[2] = {-0.5, 0.3};
    const double dt = 2e-4;
    for (int a = 0; a < 2; ++a) {
      mid.length[a] = cell.length[a] * (1 + 0.5 * rate[a] * dt);
      mid.strain_rate[a] = rate[a];
      after.length[a] = cell.length[a] * (1 + rate[a] * dt);
    }
    const StepTotals t = core.step(dt, mid, after);
    cell = after;
    if (k % 300 == 0) {
      Contacts brute;
      build_pairs_brute_force(core.particles(), cell, p.d0, brute);
      const auto all = pairs_of(brute);
      // every pair within range must be in the current list
      const auto listed = pairs_of(core.contacts());
      for (const auto& pr : all) {
        EXPECT_TRUE(std::binary_search(listed.begin(), listed.end(), pr)) << pr.first << "," << pr.second;
      }
      EXPECT_EQ(t.interacting, int(all.size()));
      ++checks;
    }
  }
  EXPECT_EQ(checks, 10);
  EXPECT_GT(core.neighbor_list().builds(), 1);
}

}  // namespace
}  // namespace cohdem::test
