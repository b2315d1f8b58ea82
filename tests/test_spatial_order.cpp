// The Hilbert storage order: a permutation that keeps neighbours in space close in memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "kernels/spatial_order.hpp"

namespace cohdem {
namespace {

// A row-major grid of n x n disks of diameter 1 in a cell of side n, listed in shuffled order.
ParticleSnapshot shuffled_grid(int n) {
  ParticleSnapshot p;
  p.resize(n * n);
  for (int k = 0; k < n * n; ++k) {
    const int shuffled = int((long long)(k)*7919 % (n * n));  // 7919 is prime: a bijection
    p.sx[shuffled] = (k % n + 0.5) / n;
    p.sy[shuffled] = (k / n + 0.5) / n;
    p.diameter[shuffled] = 1.0;
    p.mass[shuffled] = k;  // a tag to follow each disk
  }
  return p;
}

TEST(SpatialOrder, IsAPermutationAndConsecutiveDisksAreNeighbours) {
  const int n = 32;
  const ParticleSnapshot p = shuffled_grid(n);
  const double length[2] = {double(n), double(n)};
  const std::vector<int> order = hilbert_order(p, length);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int k = 0; k < n * n; ++k) ASSERT_EQ(sorted[k], k);

  const ParticleSnapshot q = reordered(p, order);
  for (int k = 0; k + 1 < n * n; ++k) {  // the curve moves one bin at a time
    const double dx = (q.sx[k + 1] - q.sx[k]) * n, dy = (q.sy[k + 1] - q.sy[k]) * n;
    EXPECT_NEAR(std::hypot(dx, dy), 1.0, 1e-9) << "step " << k;
  }
  for (int k = 0; k < n * n; ++k) {  // every field travels with its disk
    EXPECT_EQ(q.mass[k], p.mass[order[k]]);
    EXPECT_EQ(q.sx[k], p.sx[order[k]]);
  }
}

TEST(SpatialOrder, RejectsAnOrderOfTheWrongSize) {
  const ParticleSnapshot p = shuffled_grid(4);
  EXPECT_THROW(reordered(p, std::vector<int>(3, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace cohdem
