#include "neighbor_list.hpp"

#include "neighbor_bins.hpp"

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

// Sorts the rows of `values` given by `offsets` in ascending order.
void sort_rows(IndexView offsets, IndexView values, int rows) {
  Kokkos::parallel_for(
      "cohdem::sort_rows", Kokkos::RangePolicy<ExecSpace>(0, rows),
      KOKKOS_LAMBDA(int r) { sort_row(values, offsets(r), offsets(r + 1)); });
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

// Copies the history of the pairs present in `old` (matched by (i, j)); the others start at zero.
void carry_history(const Contacts& old, Contacts& now) {
  const int n_pairs = now.size();
  const PairColumns now_columns = now.columns(), old_columns = old.columns();
  IndexView i = now.first_index(), j = now.second_index();
  const bool matching = old.size() > 0 && old.particle_count() == now.particle_count();
  IndexView old_off = old.first_offset(), old_j = old.second_index();
  Kokkos::parallel_for(
      "cohdem::carry_history", Kokkos::RangePolicy<ExecSpace>(0, n_pairs), KOKKOS_LAMBDA(int p) {
        const int from = matching ? find_pair(old_off, old_j, i(p), j(p)) : -1;
        carry_pair_history(now_columns, p, old_columns, from);
      });
}

}  // namespace

bool NeighborList::needs_rebuild(double max_displacement, const PeriodicCell& cell) const {
  return builds_ == 0 || rebuild_needed(max_displacement, cell, cell_ref_, cutoff(), settings_.skin);
}

void NeighborList::build(const Particles& particles, const PeriodicCell& cell, const Contacts& previous,
                         Contacts& out) {
  const int n = particles.size();
  // The build's cutoff rounds as d_max + reach, cutoff() as (d_max + range) + skin: each as it
  // always did, so that no list or rebuild moves.
  const double reach = this->reach(), cutoff = settings_.d_max + reach;
  if (!cell_holds_cutoff(cell, cutoff)) {
    const int a = cell.width(0) < 2.0 * cutoff ? 0 : 1;  // the first axis too narrow
    std::ostringstream msg;
    if (cell.tilt == 0.0)
      msg << "periodic cell length L" << a + 1 << " = " << cell.length[a];
    else
      msg << "periodic cell width " << a + 1 << " = " << cell.width(a) << " (lengths " << cell.length[0] << ", "
          << cell.length[1] << ", tilt " << cell.tilt << ")";
    msg << " is below twice the neighbor cutoff (" << 2.0 * cutoff
        << "): the nearest-image convention needs a larger cell";
    throw CellTooSmall(msg.str());
  }
  const BinGrid grid = bin_grid_for(cell, cutoff, n);
  const int n_bins = grid.count();

  Vec2View s = particles.reduced_position();
  ScalarView d = particles.diameter();
  bin_of_ = IndexView("bin_of", n);
  IndexView bin_of = bin_of_;
  IndexView bin_count("bin_count", n_bins);
  Kokkos::parallel_for(
      "cohdem::bin_particles", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int k) {
        bin_of(k) = bin_of_disk(grid, s(k, 0), s(k, 1));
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

  const NeighborStencil stencil(cell, grid, reach, s, d, bin_of, bin_offset, bin_particles);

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
