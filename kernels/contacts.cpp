#include "contacts.hpp"

#include <string>

namespace cohdem {
namespace {

// The keys are written by whoever builds the list, so they need no zero fill; the rest start at
// zero.
template <class T>
Kokkos::View<T*, MemSpace> column_of(const std::string& label, int n_pairs, bool key) {
  if (key) return Kokkos::View<T*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, label), n_pairs);
  return Kokkos::View<T*, MemSpace>(label, n_pairs);
}

}  // namespace

void Contacts::allocate(int n_particles, int n_pairs) {
  if (n_particles != n_particles_) {
    n_particles_ = n_particles;
    first_offset_ = IndexView("first_offset", n_particles + 1);
    second_offset_ = IndexView("second_offset", n_particles + 1);
  }
  n_pairs_ = n_pairs;
  // Rebuilds are rare: storage is sized exactly, so every kernel can rely on View extents.
  // The rows of pair_fields.hpp, labelled by their accessor.
#define COHDEM_PAIR_ALLOCATE(accessor, T, column, unit, flags) \
  columns_.accessor = column_of<T>(#accessor, n_pairs, ((flags)&kKey) != 0);
  COHDEM_PAIR_FIELDS(COHDEM_PAIR_ALLOCATE)
#undef COHDEM_PAIR_ALLOCATE
  second_pairs_ = IndexView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "second_pairs"), n_pairs);
  alpha_ = ScalarView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "dashpot"), n_pairs);
  alpha_t_ = ScalarView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "tangential_dashpot"), n_pairs);
  alpha_r_ = ScalarView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "rolling_dashpot"), n_pairs);
  f_pair_ = Vec2View("pair_force", n_pairs);
  r_pair_ = Vec2View("separation", n_pairs);
  torque_i_ = ScalarView("torque_on_first", n_pairs);
  torque_j_ = ScalarView("torque_on_second", n_pairs);
}

}  // namespace cohdem
