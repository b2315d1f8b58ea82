#pragma once
// Structure-of-arrays storage of the candidate pairs of the Verlet list and of their contact
// history and forces. Pairs (i < j) are sorted by (i, j): the pairs of disk i as first index are
// the contiguous row [first_offset(i), first_offset(i+1)); the pairs where a disk is the second
// index are listed, sorted, in the second-index rows. The force on each disk is gathered over
// both rows in this fixed order, so sums do not depend on the thread count.
#include "kokkos_types.hpp"
#include "pair_fields.hpp"

namespace cohdem {

// The device arrays of the rows of pair_fields.hpp, Views only: what a kernel that handles each
// of these fields (the history carried across rebuilds) captures.
struct PairColumns {
#define COHDEM_PAIR_VIEW(accessor, T, column, unit, flags) Kokkos::View<T*, MemSpace> accessor;
  COHDEM_PAIR_FIELDS(COHDEM_PAIR_VIEW)
#undef COHDEM_PAIR_VIEW
};

class Contacts {
 public:
  int size() const { return n_pairs_; }
  int particle_count() const { return n_particles_; }

  // One accessor per row of pair_fields.hpp: first_index(), second_index(), state(),
  // normal_force(), tangential_force(), rolling_moment().
#define COHDEM_PAIR_ACCESSOR(accessor, T, column, unit, flags) \
  Kokkos::View<T*, MemSpace> accessor() const { return columns_.accessor; }
  COHDEM_PAIR_FIELDS(COHDEM_PAIR_ACCESSOR)
#undef COHDEM_PAIR_ACCESSOR
  const PairColumns& columns() const { return columns_; }

  IndexView first_offset() const { return first_offset_; }    // N + 1 entries
  IndexView second_offset() const { return second_offset_; }  // N + 1 entries
  IndexView second_pairs() const { return second_pairs_; }    // pair ids, by second index

  // Dashpot coefficients of each pair, set at each build: normal alpha_N = 2 zeta sqrt(m_ij K_N),
  // and the optional tangential and rolling ones (zero when off).
  ScalarView dashpot() const { return alpha_; }
  ScalarView tangential_dashpot() const { return alpha_t_; }
  ScalarView rolling_dashpot() const { return alpha_r_; }

  // Outputs of the last force evaluation, besides normal_force().
  Vec2View pair_force() const { return f_pair_; }  // total force on j from i, dashpots included
  Vec2View separation() const { return r_pair_; }  // r_j - r_i (zero if not interacting)
  ScalarView torque_on_first() const { return torque_i_; }
  ScalarView torque_on_second() const { return torque_j_; }

  // Allocates storage for n pairs among n_particles disks (contents undefined).
  void allocate(int n_particles, int n_pairs);

 private:
  int n_particles_ = 0, n_pairs_ = 0;
  PairColumns columns_;
  IndexView first_offset_, second_offset_, second_pairs_;
  ScalarView torque_i_, torque_j_, alpha_, alpha_t_, alpha_r_;
  Vec2View f_pair_, r_pair_;
};

}  // namespace cohdem
