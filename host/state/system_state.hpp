#pragma once
// Everything that defines the dynamical state of a run at one instant: enough to continue it
// exactly (restart) and to analyse or draw it.
#include <string>

#include "kernels/cell_motion.hpp"  // CellState
#include "kernels/periodic_cell.hpp"
#include "kernels/snapshot.hpp"

namespace cohdem {

// A cell with a tilt or a shear rate (a simple-shear path's states). The pictures, the XDMF and
// LAMMPS exports and the density field still lay a state out in a rectangle: they refuse a
// sheared one by name rather than place its disks wrongly.
inline bool is_sheared(const CellState& c) { return c.tilt != 0.0 || c.shear_rate != 0.0; }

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
