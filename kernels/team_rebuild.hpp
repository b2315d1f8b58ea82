#pragma once
// The neighbor build inside a team (the team path, team_steps.hpp): the phases of
// NeighborList::build, each split among the team's threads with a barrier between them, into one
// of the two lists of TeamLists. The listed pairs are every pair within reach, each row sorted,
// and the history and the pair constants are those of the host's build (neighbor_bins.hpp,
// PairConstantsKernel): the same list, pair for pair, whichever thread counted or binned what.
#include "neighbor_bins.hpp"
#include "pair_forces.hpp"
#include "team_barrier.hpp"
#include "team_lists.hpp"

namespace cohdem {

// What a team's build reads and writes: the disks, the reference positions it resets, the two
// capacity lists with their constants kernels, and the scratch of TeamLists.
template <class Law>
struct TeamBuild {
  Vec2View s, s_ref;
  ScalarView d;
  ListArrays lists[2];
  PairConstantsKernel<Law> constants[2];
  BuildScratch scratch;
  int n = 0, capacity = 0, bin_capacity = 0;
  double cutoff = 0.0, reach = 0.0;  // the list's largest distance between centers, and gap
};

// offsets[k] = counts[0] + ... + counts[k - 1] for k <= n, the counts reset to zero (they count
// the rows' fill next); one thread's work.
KOKKOS_INLINE_FUNCTION void scan_and_reset(const IndexView& counts, const IndexView& offsets, int n) {
  int sum = 0;
  for (int k = 0; k < n; ++k) {
    offsets(k) = sum;
    sum += counts(k);
    counts(k) = 0;
  }
  offsets(n) = sum;
}

// Builds the list of the disks at `cell` into b.lists[to], carrying the history of `from`, and
// resets the reference positions; returns its pair count. Returns -1, with the reference and the
// list `from` untouched, where the team cannot build: a cell too small for the cutoff, or more
// bins or pairs than TeamLists has room for. The host's build then takes the step (and names a
// cell too small). Every thread of the team calls it and gets the same answer.
template <class Law>
KOKKOS_INLINE_FUNCTION int team_build(const TeamBuild<Law>& b, const PeriodicCell& cell, const ListArrays& from, int to,
                                      TeamSync& sync) {
  if (!cell_holds_cutoff(cell, b.cutoff)) return -1;
  const BinGrid grid = bin_grid_for(cell, b.cutoff, b.n);
  const int bins = grid.count();
  if (bins > b.bin_capacity) return -1;
  const BuildScratch& w = b.scratch;
  const int rank = sync.rank(), size = sync.size();
  const int k0 = first_chunk(b.n, rank, size), k1 = first_chunk(b.n, rank + 1, size);  // this thread's disks
  const ListArrays& now = b.lists[to];
  for (int q = first_chunk(bins, rank, size); q < first_chunk(bins, rank + 1, size); ++q) w.bin_count(q) = 0;
  for (int k = k0; k < k1; ++k) w.second_count(k) = 0;
  sync();
  for (int k = k0; k < k1; ++k) {
    w.bin_of(k) = bin_of_disk(grid, b.s(k, 0), b.s(k, 1));
    Kokkos::atomic_increment(&w.bin_count(w.bin_of(k)));
  }
  sync();
  if (rank == 0) scan_and_reset(w.bin_count, w.bin_offset, bins);
  sync();
  for (int k = k0; k < k1; ++k) {
    const int q = w.bin_of(k);
    w.bin_particles(w.bin_offset(q) + Kokkos::atomic_fetch_add(&w.bin_count(q), 1)) = k;
  }
  sync();
  const NeighborStencil stencil(cell, grid, b.reach, b.s, b.d, w.bin_of, w.bin_offset, w.bin_particles);
  for (int i = k0; i < k1; ++i) {
    int count = 0;
    stencil.for_each(i, [&](int) { ++count; });
    w.first_count(i) = count;
  }
  sync();
  if (rank == 0) scan_and_reset(w.first_count, now.first_offset, b.n);
  sync();
  const int pairs = now.first_offset(b.n);
  if (pairs > b.capacity) return -1;
  const IndexView pi = now.columns.first_index, pj = now.columns.second_index;
  for (int i = k0; i < k1; ++i) {
    int q = now.first_offset(i);
    stencil.for_each(i, [&](int j) {
      pi(q) = i;
      pj(q) = j;
      ++q;
    });
    sort_row(pj, now.first_offset(i), now.first_offset(i + 1));
  }
  sync();
  const int p0 = first_chunk(pairs, rank, size), p1 = first_chunk(pairs, rank + 1, size);  // this thread's pairs
  for (int p = p0; p < p1; ++p) Kokkos::atomic_increment(&w.second_count(pj(p)));
  sync();
  if (rank == 0) scan_and_reset(w.second_count, now.second_offset, b.n);
  sync();
  for (int p = p0; p < p1; ++p) {
    const int k = pj(p);
    now.second_pairs(now.second_offset(k) + Kokkos::atomic_fetch_add(&w.second_count(k), 1)) = p;
  }
  sync();
  for (int k = k0; k < k1; ++k) {
    sort_row(now.second_pairs, now.second_offset(k), now.second_offset(k + 1));
    b.s_ref(k, 0) = b.s(k, 0);
    b.s_ref(k, 1) = b.s(k, 1);
  }
  for (int p = p0; p < p1; ++p) {
    const int old = from.size > 0 ? find_pair(from.first_offset, from.columns.second_index, pi(p), pj(p)) : -1;
    carry_pair_history(now.columns, p, from.columns, old);
    b.constants[to](p);
  }
  sync();
  return pairs;
}

}  // namespace cohdem
