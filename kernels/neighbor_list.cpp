#include "neighbor_list.hpp"

#if !defined(COHDEM_SERIAL_INLINE)
#include "rebuild_test.hpp"
#endif

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cohdem {
namespace {

// Exclusive prefix sum of counts[0..n) into offsets[0..n], returns the total.
int exclusive_scan(IndexView counts, IndexView offsets, int n) {
  int total = 0;
  Kokkos::parallel_scan(
      "cohdem::exclusive_scan", Kokkos::RangePolicy<ExecSpace>(0, n),
      KOKKOS_LAMBDA(int k, int& sum, bool final) {
        if (final) offsets(k) = sum;
        sum += counts(k);
      },
      total);
  Kokkos::deep_copy(Kokkos::subview(offsets, n), total);
  return total;
}

// Sorts the rows of `values` given by `offsets` in ascending order (rows are short).
void sort_rows(IndexView offsets, IndexView values, int rows) {
  Kokkos::parallel_for(
      "cohdem::sort_rows", Kokkos::RangePolicy<ExecSpace>(0, rows), KOKKOS_LAMBDA(int r) {
        for (int a = offsets(r) + 1; a < offsets(r + 1); ++a) {
          const int v = values(a);
          int b = a - 1;
          while (b >= offsets(r) && values(b) > v) {
            values(b + 1) = values(b);
            --b;
          }
          values(b + 1) = v;
        }
      });
}

// Fills the second-index rows of `c` from its (already filled) first-index arrays.
void build_second_rows(Contacts& c, int n_particles) {
  const int n_pairs = c.size();
  IndexView counts("second_counts", n_particles);
  IndexView j = c.second_index();
  Kokkos::parallel_for(
      "cohdem::count_second", Kokkos::RangePolicy<ExecSpace>(0, n_pairs),
      KOKKOS_LAMBDA(int p) { Kokkos::atomic_increment(&counts(j(p))); });
  IndexView offsets = c.second_offset();
  exclusive_scan(counts, offsets, n_particles);
  Kokkos::deep_copy(counts, 0);
  IndexView pairs = c.second_pairs();
  Kokkos::parallel_for(
      "cohdem::fill_second", Kokkos::RangePolicy<ExecSpace>(0, n_pairs), KOKKOS_LAMBDA(int p) {
        const int k = j(p);
        pairs(offsets(k) + Kokkos::atomic_fetch_add(&counts(k), 1)) = p;
      });
  sort_rows(offsets, pairs, n_particles);
}

// The history of old pair `from` (none when from < 0) as that of pair p of `now`: every kHistory
// row of pair_fields.hpp.
KOKKOS_INLINE_FUNCTION void carry_pair_history(const PairColumns& now, int p, const PairColumns& old, int from) {
#define COHDEM_CARRY(accessor, T, column, unit, flags) \
  if constexpr (((flags)&kHistory) != 0) now.accessor(p) = from >= 0 ? old.accessor(from) : static_cast<T>(0);
  COHDEM_PAIR_FIELDS(COHDEM_CARRY)
#undef COHDEM_CARRY
}

// Copies the history of the pairs present in `old` (matched by (i, j)); the others start at zero.
void carry_history(const Contacts& old, Contacts& now) {
  const int n_pairs = now.size();
  const PairColumns now_columns = now.columns(), old_columns = old.columns();
  IndexView i = now.first_index(), j = now.second_index();
  const bool matching = old.size() > 0 && old.particle_count() == now.particle_count();
  IndexView old_off = old.first_offset(), old_j = old.second_index();
  Kokkos::parallel_for(
      "cohdem::carry_history", Kokkos::RangePolicy<ExecSpace>(0, n_pairs), KOKKOS_LAMBDA(int p) {
        int from = -1;
        if (matching) {
          int lo = old_off(i(p)), hi = old_off(i(p) + 1);
          while (lo < hi) {  // binary search of j(p) in the sorted old row of i(p)
            const int mid = (lo + hi) / 2;
            if (old_j(mid) < j(p))
              lo = mid + 1;
            else
              hi = mid;
          }
          if (lo < old_off(i(p) + 1) && old_j(lo) == j(p)) from = lo;
        }
        carry_pair_history(now_columns, p, old_columns, from);
      });
}

struct BinGrid {
  int nx, ny;
};

// Bin of reduced coordinate s among n. A NaN or a value outside [0, 1) lands in an edge bin
// instead of indexing outside the grid (int(NaN) is undefined): a broken position must reach the
// finite watchdog (host/state/finite_watchdog.hpp), not crash the build.
KOKKOS_INLINE_FUNCTION int bin_index(double s, int n) {
  const double x = s * n;
  return x > 0.0 ? (x < double(n) ? int(x) : n - 1) : 0;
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

}  // namespace

bool NeighborList::needs_rebuild(double max_displacement, const PeriodicCell& cell) const {
  return builds_ == 0 || rebuild_needed(max_displacement, cell, cell_ref_, cutoff(), settings_.skin);
}

void NeighborList::build(const Particles& particles, const PeriodicCell& cell, const Contacts& previous,
                         Contacts& out) {
  const int n = particles.size();
  const double reach = settings_.range + settings_.skin;  // largest listed gap
  const double cutoff = settings_.d_max + reach;
  const double width[2] = {cell.width(0), cell.width(1)};
  for (int a = 0; a < 2; ++a) {
    if (width[a] < 2.0 * cutoff) {
      std::ostringstream msg;
      if (cell.tilt == 0.0)
        msg << "periodic cell length L" << a + 1 << " = " << cell.length[a];
      else
        msg << "periodic cell width " << a + 1 << " = " << width[a] << " (lengths " << cell.length[0] << ", "
            << cell.length[1] << ", tilt " << cell.tilt << ")";
      msg << " is below twice the neighbor cutoff (" << 2.0 * cutoff
          << "): the nearest-image convention needs a larger cell";
      throw CellTooSmall(msg.str());
    }
  }
  // Bins at least a cutoff wide (across the faces of a sheared cell: the bins are parallelograms
  // of reduced coordinates), and at most 2 sqrt(N) + 3 along a side: a dilute sample would
  // otherwise allocate a bin for every empty patch of its cell (the list is the same either way).
  const double most = 2.0 * std::sqrt(double(n)) + 3.0;
  const BinGrid grid{std::max(1, int(std::min(width[0] / cutoff, most))),
                     std::max(1, int(std::min(width[1] / cutoff, most)))};
  const int n_bins = grid.nx * grid.ny;

  Vec2View s = particles.reduced_position();
  ScalarView d = particles.diameter();
  bin_of_ = IndexView("bin_of", n);
  IndexView bin_of = bin_of_;
  IndexView bin_count("bin_count", n_bins);
  Kokkos::parallel_for(
      "cohdem::bin_particles", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int k) {
        const int bx = bin_index(s(k, 0), grid.nx);
        const int by = bin_index(s(k, 1), grid.ny);
        bin_of(k) = bx + grid.nx * by;
        Kokkos::atomic_increment(&bin_count(bin_of(k)));
      });
  bin_offset_ = IndexView("bin_offset", n_bins + 1);
  bin_particles_ = IndexView("bin_particles", n);
  IndexView bin_offset = bin_offset_, bin_particles = bin_particles_;
  exclusive_scan(bin_count, bin_offset, n_bins);
  Kokkos::deep_copy(bin_count, 0);
  Kokkos::parallel_for(
      "cohdem::fill_bins", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int k) {
        const int b = bin_of(k);
        bin_particles(bin_offset(b) + Kokkos::atomic_fetch_add(&bin_count(b), 1)) = k;
      });

  const NeighborStencil stencil{cell,
                                grid.nx,
                                grid.ny,
                                grid.nx >= 3 ? -1 : 0,
                                grid.nx >= 2 ? 1 : 0,
                                grid.ny >= 3 ? -1 : 0,
                                grid.ny >= 2 ? 1 : 0,
                                reach,
                                s,
                                d,
                                bin_of,
                                bin_offset,
                                bin_particles};

  IndexView counts("pair_counts", n);
  Kokkos::parallel_for(
      "cohdem::count_pairs", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        int count = 0;
        stencil.for_each(i, [&](int) { ++count; });
        counts(i) = count;
      });
  Contacts fresh;
  fresh.allocate(n, 0);
  const int n_pairs = exclusive_scan(counts, fresh.first_offset(), n);
  IndexView first_offset = fresh.first_offset(), second_offset = fresh.second_offset();
  fresh.allocate(n, n_pairs);
  IndexView pi = fresh.first_index(), pj = fresh.second_index();
  Kokkos::parallel_for(
      "cohdem::fill_pairs", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        int q = first_offset(i);
        stencil.for_each(i, [&](int j) {
          pi(q) = i;
          pj(q) = j;
          ++q;
        });
      });
  sort_rows(first_offset, pj, n);
  build_second_rows(fresh, n);
  carry_history(previous, fresh);
  out = fresh;

  s_ref_ = Vec2View("reference_position", n);
  Kokkos::deep_copy(s_ref_, s);
  cell_ref_ = cell;
  ++builds_;
}

void build_pairs_brute_force(const Particles& particles, const PeriodicCell& cell, double cutoff_gap, Contacts& out) {
  const int n = particles.size();
  auto s = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particles.reduced_position());
  auto d = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particles.diameter());
  std::vector<int> first, second, offsets(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    offsets[i] = int(first.size());
    for (int j = i + 1; j < n; ++j) {
      double rx, ry;
      cell.separation(s(i, 0), s(i, 1), s(j, 0), s(j, 1), rx, ry);
      if (std::sqrt(rx * rx + ry * ry) - 0.5 * (d(i) + d(j)) < cutoff_gap) {
        first.push_back(i);
        second.push_back(j);
      }
    }
  }
  offsets[n] = int(first.size());
  out.allocate(n, int(first.size()));
  auto hi = Kokkos::create_mirror_view(out.first_index());
  auto hj = Kokkos::create_mirror_view(out.second_index());
  auto ho = Kokkos::create_mirror_view(out.first_offset());
  for (size_t p = 0; p < first.size(); ++p) {
    hi(p) = first[p];
    hj(p) = second[p];
  }
  for (int k = 0; k <= n; ++k) ho(k) = offsets[k];
  Kokkos::deep_copy(out.first_index(), hi);
  Kokkos::deep_copy(out.second_index(), hj);
  Kokkos::deep_copy(out.first_offset(), ho);
  build_second_rows(out, n);
  Contacts none;
  carry_history(none, out);
}

}  // namespace cohdem
