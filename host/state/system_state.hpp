#pragma once
// Everything that defines the dynamical state of a run at one instant: enough to continue it
// exactly (restart) and to analyse or draw it.
#include <string>

#include "kernels/snapshot.hpp"

namespace cohdem {

// The cell h = [[L1, tilt], [0, L2]] and its rates (kernels/periodic_cell.hpp).
struct CellState {
  double length[2] = {1.0, 1.0};
  double rate[2] = {0.0, 0.0};  // dL_a/dt
  double tilt = 0.0;            // h_12, within +-L1/2
  double shear_rate = 0.0;      // (dh/dt h^-1)_12
};

struct SystemState {
  ParticleSnapshot particles;
  ContactSnapshot contacts;  // interacting pairs with history and forces
  CellState cell;
  double time = 0.0;
  long long step = 0;
  double pressure = 0.0;                   // imposed pressure P (absolute units)
  double stress[2][2] = {{0, 0}, {0, 0}};  // sigma_ab from the contact forces
};

}  // namespace cohdem
