#pragma once
// The fabric of a state: the tensor of its contact orientations and the anisotropies of the
// contact normals, normal forces and tangential forces (Rothenburg and Bathurst's second-order
// Fourier forms in 2D), over the contacts (h < 0) only:
//   E(theta)   = (1 / 2 pi) (1 + a_c cos 2 (theta - theta_c))     contact normals
//   F_N(theta) = <F_N> (1 + a_n cos 2 (theta - theta_n))          mean normal force
//   F_T(theta) = -<F_N> a_t sin 2 (theta - theta_t)               mean tangential force
// each read from the deviator of a tensor sum. To first order in the anisotropies, the deviatoric
// stress ratio of a state is q / p = (a_c + a_n + a_t) / 2 when the principal directions agree.
#include "host/state/system_state.hpp"

namespace cohdem {

struct Fabric {
  int contacts = 0;
  double f11 = 0.5, f22 = 0.5, f12 = 0;          // <n_a n_b>, trace 1
  double a_c = 0, a_n = 0, a_t = 0;              // anisotropies (>= 0)
  double theta_c = 0, theta_n = 0, theta_t = 0;  // their principal directions, radians in (-pi/2, pi/2]
};

Fabric fabric_of(const SystemState& state);

}  // namespace cohdem
