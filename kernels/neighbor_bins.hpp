#pragma once
// The pieces of a neighbor build that both builders share: NeighborList::build (a kernel launch
// per phase, neighbor_list.cpp) and the team path's build inside a team (team_rebuild.hpp). The
// grid of bins, the bin of a disk, the 3x3 stencil that lists a disk's neighbors, the sort of a
// row and the history carried from the old list: so both give the same list, pair for pair.
#include "contacts.hpp"
#include "device_math.hpp"
#include "periodic_cell.hpp"

namespace cohdem {

struct BinGrid {
  int nx, ny;
  KOKKOS_INLINE_FUNCTION int count() const { return nx * ny; }
};

// Bins along a side are at most 2 sqrt(N) + 3: a dilute sample would otherwise allocate a bin for
// every empty patch of its cell (the list is the same either way).
KOKKOS_INLINE_FUNCTION double most_bins_per_side(int n) { return 2.0 * dm::sqrt(double(n)) + 3.0; }

// Whether the cell is at least twice the cutoff wide across both pairs of faces: the
// nearest-image convention would miss pairs otherwise.
KOKKOS_INLINE_FUNCTION bool cell_holds_cutoff(const PeriodicCell& cell, double cutoff) {
  return cell.width(0) >= 2.0 * cutoff && cell.width(1) >= 2.0 * cutoff;
}

// Bins at least a cutoff wide (across the faces of a sheared cell: the bins are parallelograms of
// reduced coordinates), at most most_bins_per_side(n) along a side.
KOKKOS_INLINE_FUNCTION BinGrid bin_grid_for(const PeriodicCell& cell, double cutoff, int n) {
  const double most = most_bins_per_side(n);
  return {dm::max(1, int(dm::min(cell.width(0) / cutoff, most))), dm::max(1, int(dm::min(cell.width(1) / cutoff, most)))};
}

// Bin of reduced coordinate s among n. A NaN or a value outside [0, 1) lands in an edge bin
// instead of indexing outside the grid (int(NaN) is undefined): a broken position must reach the
// finite watchdog (host/state/finite_watchdog.hpp), not crash the build.
KOKKOS_INLINE_FUNCTION int bin_index(double s, int n) {
  const double x = s * n;
  return x > 0.0 ? (x < double(n) ? int(x) : n - 1) : 0;
}

KOKKOS_INLINE_FUNCTION int bin_of_disk(const BinGrid& grid, double sx, double sy) {
  return bin_index(sx, grid.nx) + grid.nx * bin_index(sy, grid.ny);
}

// Visits the listed neighbors j > i of disk i in the 3x3 bins around it. With fewer than 3 bins
// along an axis the -1 and +1 neighbors coincide, so the stencil shrinks.
struct NeighborStencil {
  PeriodicCell cell;
  int nx, ny, x_lo, x_hi, y_lo, y_hi;
  double reach;  // largest listed gap
  Vec2View s;
  ScalarView d;
  IndexView bin_of, bin_offset, bin_particles;

  KOKKOS_INLINE_FUNCTION NeighborStencil(const PeriodicCell& cell_, const BinGrid& grid, double reach_, Vec2View s_,
                                         ScalarView d_, IndexView bin_of_, IndexView bin_offset_,
                                         IndexView bin_particles_)
      : cell(cell_),
        nx(grid.nx),
        ny(grid.ny),
        x_lo(grid.nx >= 3 ? -1 : 0),
        x_hi(grid.nx >= 2 ? 1 : 0),
        y_lo(grid.ny >= 3 ? -1 : 0),
        y_hi(grid.ny >= 2 ? 1 : 0),
        reach(reach_),
        s(s_),
        d(d_),
        bin_of(bin_of_),
        bin_offset(bin_offset_),
        bin_particles(bin_particles_) {}

  template <class Visit>
  KOKKOS_INLINE_FUNCTION void for_each(int i, Visit&& visit) const {
    const int bx = bin_of(i) % nx, by = bin_of(i) / nx;
    for (int oy = y_lo; oy <= y_hi; ++oy) {
      for (int ox = x_lo; ox <= x_hi; ++ox) {
        const int b = (bx + ox + nx) % nx + nx * ((by + oy + ny) % ny);
        for (int q = bin_offset(b); q < bin_offset(b + 1); ++q) {
          const int j = bin_particles(q);
          if (j <= i) continue;
          double rx, ry;
          cell.separation(s(i, 0), s(i, 1), s(j, 0), s(j, 1), rx, ry);
          const double lim = 0.5 * (d(i) + d(j)) + reach;
          if (rx * rx + ry * ry < lim * lim) visit(j);
        }
      }
    }
  }
};

// Sorts values[lo, hi) in ascending order (rows are short: insertion).
KOKKOS_INLINE_FUNCTION void sort_row(const IndexView& values, int lo, int hi) {
  for (int a = lo + 1; a < hi; ++a) {
    const int v = values(a);
    int b = a - 1;
    while (b >= lo && values(b) > v) {
      values(b + 1) = values(b);
      --b;
    }
    values(b + 1) = v;
  }
}

// The index of pair (i, j) in a list's sorted rows (first_offset, second_index), or -1.
KOKKOS_INLINE_FUNCTION int find_pair(const IndexView& first_offset, const IndexView& second_index, int i, int j) {
  int lo = first_offset(i), hi = first_offset(i + 1);
  while (lo < hi) {  // binary search of j in the sorted row of i
    const int mid = (lo + hi) / 2;
    if (second_index(mid) < j)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo < first_offset(i + 1) && second_index(lo) == j ? lo : -1;
}

// The history of old pair `from` (none when from < 0) as that of pair p of `now`: every kHistory
// row of pair_fields.hpp.
KOKKOS_INLINE_FUNCTION void carry_pair_history(const PairColumns& now, int p, const PairColumns& old, int from) {
#define COHDEM_CARRY(accessor, T, column, unit, flags) \
  if constexpr (((flags)&kHistory) != 0) now.accessor(p) = from >= 0 ? old.accessor(from) : static_cast<T>(0);
  COHDEM_PAIR_FIELDS(COHDEM_CARRY)
#undef COHDEM_CARRY
}

}  // namespace cohdem
