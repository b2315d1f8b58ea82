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
}

}  // namespace cohdem
