#pragma once
// Structure-of-arrays storage of the candidate pairs of the Verlet list and of their contact
// history and forces. Pairs (i < j) are sorted by (i, j): the pairs of disk i as first index are
// the contiguous row [first_offset(i), first_offset(i+1)); the pairs where a disk is the second
// index are listed, sorted, in the second-index rows. The force on each disk is gathered over
// both rows in this fixed order, so sums do not depend on the thread count.
#include "kokkos_types.hpp"

namespace cohdem {

class Contacts {
 public:
  int size() const { return n_pairs_; }
  int particle_count() const { return n_particles_; }

  IndexView first_index() const { return i_; }
  IndexView second_index() const { return j_; }
  IndexView first_offset() const { return first_offset_; }     // N + 1 entries
  IndexView second_offset() const { return second_offset_; }   // N + 1 entries
  IndexView second_pairs() const { return second_pairs_; }     // pair ids, by second index

  // History carried across steps and rebuilds.
  ScalarView tangential_force() const { return f_t_; }
  ScalarView rolling_moment() const { return gamma_; }
  StateView state() const { return state_; }

  // Dashpot coefficients of each pair, set at each build: normal alpha_N = 2 zeta sqrt(m_ij K_N),
  // and the optional tangential and rolling ones (zero when off).
  ScalarView dashpot() const { return alpha_; }
  ScalarView tangential_dashpot() const { return alpha_t_; }
  ScalarView rolling_dashpot() const { return alpha_r_; }

  // Outputs of the last force evaluation.
  // Static F_N = F_N^e + F_N^a, compression positive: the normal dashpot is motion, not balance.
  ScalarView normal_force() const { return f_n_; }
  Vec2View pair_force() const { return f_pair_; }          // total force on j from i, dashpots included
  Vec2View separation() const { return r_pair_; }          // r_j - r_i (zero if not interacting)
  ScalarView torque_on_first() const { return torque_i_; }
  ScalarView torque_on_second() const { return torque_j_; }

  // Allocates storage for n pairs among n_particles disks (contents undefined).
  void allocate(int n_particles, int n_pairs);

 private:
  int n_particles_ = 0, n_pairs_ = 0;
  IndexView i_, j_, first_offset_, second_offset_, second_pairs_;
  ScalarView f_t_, gamma_, f_n_, torque_i_, torque_j_, alpha_, alpha_t_, alpha_r_;
  Vec2View f_pair_, r_pair_;
  StateView state_;
};

}  // namespace cohdem
