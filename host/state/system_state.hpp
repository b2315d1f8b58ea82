#pragma once
// Everything that defines the dynamical state of a run at one instant: enough to continue it
// exactly (restart) and to analyse or draw it.
#include <string>

#include "kernels/periodic_cell.hpp"
#include "kernels/snapshot.hpp"

namespace cohdem {

// The cell h = [[L1, tilt], [0, L2]] and its rates (kernels/periodic_cell.hpp).
struct CellState {
  double length[2] = {1.0, 1.0};
  double rate[2] = {0.0, 0.0};  // dL_a/dt
  double tilt = 0.0;            // h_12, within +-L1/2
  double shear_rate = 0.0;      // (dh/dt h^-1)_12
};

// A cell with a tilt or a shear rate (a simple-shear path's states). The pictures, the XDMF and
// LAMMPS exports and the density field still lay a state out in a rectangle: they refuse a
// sheared one by name rather than place its disks wrongly.
inline bool is_sheared(const CellState& c) { return c.tilt != 0.0 || c.shear_rate != 0.0; }

// The cell as the kernels see it (shape, rates) from its state.
inline PeriodicCell periodic_cell_of(const CellState& cell) {
  PeriodicCell c;
  for (int a = 0; a < 2; ++a) {
    c.length[a] = cell.length[a];
    c.strain_rate[a] = cell.rate[a] / cell.length[a];
  }
  c.tilt = cell.tilt;
  c.shear_rate = cell.shear_rate;
  return c;
}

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
