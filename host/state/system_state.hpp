#pragma once
// Everything that defines the dynamical state of a run at one instant: enough to continue it
// exactly (restart) and to analyse or draw it.
#include <string>

#include "kernels/snapshot.hpp"

namespace cohdem {

struct CellState {
  double length[2] = {1.0, 1.0};
  double rate[2] = {0.0, 0.0};  // dL_a/dt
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
