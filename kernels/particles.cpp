#include "particles.hpp"

namespace cohdem {

void Particles::resize(int n) {
  n_ = n;
  s_ = Vec2View("reduced_position", n);
  v_ = Vec2View("velocity", n);
  v_pred_ = Vec2View("predicted_velocity", n);
  f_ = Vec2View("force", n);
  theta_ = ScalarView("rotation", n);
  omega_ = ScalarView("angular_velocity", n);
  d_ = ScalarView("diameter", n);
  m_ = ScalarView("mass", n);
  inertia_ = ScalarView("inertia", n);
  torque_ = ScalarView("torque", n);
  inv_m_ = ScalarView("inverse_mass", n);
  inv_inertia_ = ScalarView("inverse_inertia", n);
}

void Particles::update_inverses() {
  const ScalarView m = m_, inertia = inertia_, inv_m = inv_m_, inv_inertia = inv_inertia_;
  Kokkos::parallel_for(
      "cohdem::inverse_masses", Kokkos::RangePolicy<ExecSpace>(0, n_), KOKKOS_LAMBDA(int k) {
        inv_m(k) = 1.0 / m(k);
        inv_inertia(k) = 1.0 / inertia(k);
      });
}

}  // namespace cohdem
