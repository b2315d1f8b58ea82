#include "team_lists.hpp"

#include <cmath>

#include "neighbor_bins.hpp"

namespace cohdem {

ListArrays list_arrays(const Contacts& c) {
  return {c.columns(), c.first_offset(), c.second_offset(), c.second_pairs(), c.size()};
}

void TeamLists::ensure(int n_particles, int pairs, double headroom) {
  if (n_particles != n_particles_) {
    n_particles_ = n_particles;
    const int side = int(most_bins_per_side(n_particles));
    bin_capacity_ = side * side;
    scratch.bin_of = IndexView("team_bin_of", n_particles);
    scratch.bin_count = IndexView("team_bin_count", bin_capacity_);
    scratch.bin_offset = IndexView("team_bin_offset", bin_capacity_ + 1);
    scratch.bin_particles = IndexView("team_bin_particles", n_particles);
    scratch.first_count = IndexView("team_first_count", n_particles);
    scratch.second_count = IndexView("team_second_count", n_particles);
    capacity_ = -1;
  }
  // Reallocated before a build could run out of room: when less than half the headroom is left.
  if (capacity_ >= pairs * (1.0 + 0.5 * (headroom - 1.0))) return;
  capacity_ = int(std::ceil(pairs * headroom));
  for (Contacts& list : lists_) list.allocate(n_particles, capacity_);
  pair_partials = PartialsView("team_pair_partials", std::max(1, chunk_count(capacity_)), kPairSlots);
}

void copy_list_prefix(const Contacts& from, int pairs, Contacts& to) {
  to.allocate(from.particle_count(), pairs);
  Kokkos::deep_copy(to.first_offset(), from.first_offset());
  Kokkos::deep_copy(to.second_offset(), from.second_offset());
  const PairColumns src = from.columns(), dst = to.columns();
  const IndexView src_second = from.second_pairs(), dst_second = to.second_pairs();
  const ScalarView src_a = from.dashpot(), src_at = from.tangential_dashpot(), src_ar = from.rolling_dashpot();
  const ScalarView dst_a = to.dashpot(), dst_at = to.tangential_dashpot(), dst_ar = to.rolling_dashpot();
  const ScalarView src_ti = from.torque_on_first(), src_tj = from.torque_on_second();
  const ScalarView dst_ti = to.torque_on_first(), dst_tj = to.torque_on_second();
  const Vec2View src_f = from.pair_force(), src_r = from.separation(), dst_f = to.pair_force(), dst_r = to.separation();
  Kokkos::parallel_for(
      "cohdem::copy_list_prefix", Kokkos::RangePolicy<ExecSpace>(0, pairs), KOKKOS_LAMBDA(int p) {
#define COHDEM_COPY_PAIR(accessor, T, column, unit, flags) dst.accessor(p) = src.accessor(p);
        COHDEM_PAIR_FIELDS(COHDEM_COPY_PAIR)
#undef COHDEM_COPY_PAIR
        dst_second(p) = src_second(p);
        dst_a(p) = src_a(p);
        dst_at(p) = src_at(p);
        dst_ar(p) = src_ar(p);
        dst_ti(p) = src_ti(p);
        dst_tj(p) = src_tj(p);
        for (int a = 0; a < 2; ++a) {
          dst_f(p, a) = src_f(p, a);
          dst_r(p, a) = src_r(p, a);
        }
      });
}

}  // namespace cohdem
