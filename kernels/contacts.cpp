#include "contacts.hpp"

namespace cohdem {

void Contacts::allocate(int n_particles, int n_pairs) {
  if (n_particles != n_particles_) {
    n_particles_ = n_particles;
    first_offset_ = IndexView("first_offset", n_particles + 1);
    second_offset_ = IndexView("second_offset", n_particles + 1);
  }
  n_pairs_ = n_pairs;
  // Rebuilds are rare: storage is sized exactly, so every kernel can rely on View extents.
  i_ = IndexView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "first_index"), n_pairs);
  j_ = IndexView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "second_index"), n_pairs);
  second_pairs_ = IndexView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "second_pairs"), n_pairs);
  f_t_ = ScalarView("tangential_force", n_pairs);
  gamma_ = ScalarView("rolling_moment", n_pairs);
  state_ = StateView("state", n_pairs);
  f_n_ = ScalarView("normal_force", n_pairs);
  alpha_ = ScalarView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "dashpot"), n_pairs);
  alpha_t_ = ScalarView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "tangential_dashpot"), n_pairs);
  alpha_r_ = ScalarView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "rolling_dashpot"), n_pairs);
  f_pair_ = Vec2View("pair_force", n_pairs);
  r_pair_ = Vec2View("separation", n_pairs);
  torque_i_ = ScalarView("torque_on_first", n_pairs);
  torque_j_ = ScalarView("torque_on_second", n_pairs);
}

}  // namespace cohdem
