#pragma once
// Motion of the periodic cell h = [[L1, tilt], [0, L2]] (kernels/periodic_cell.hpp). Each of its
// three components c = 11, 22, 12 is driven on its own (a mask, as YADE's stressMask): either
// at a prescribed rate, or stress-controlled by a Parrinello-Rahman-type equation
//   M l_c^2 d e_c / dt = A (sigma_c - sigma_imposed,c) - M c l_c^2 e_c,
// in the rates e = (dL1/dt / L1, dL2/dt / L2, shear = (dh/dt h^-1)_12) with l = (L1, L2, L2),
// and the strain-rate cap |e_c| <= eps_dot_max (MODEL.md section 4). The isotropic program
// imposes sigma_11 = sigma_22 = P with the shear held at rate 0: its cell stays rectangular.
//
// The stress answers a change of the rates at once through the normal dashpots of the contacts
// (an affine rate is a closing rate of every contact), with a coefficient that dwarfs a light
// cell's mass: integrated explicitly, a cell lighter than about alpha_N r^2 dt / A per contact
// diverges. The kicks therefore take that part of the stress at the new rates (a linear solve
// over the stress-controlled components per half-kick, docs/NUMERICS.md "Stress control"),
// which is stable for any mass and has the massless cell as its limit.
#include "host/state/system_state.hpp"
#include "kernels/cell_motion.hpp"  // CellControlSettings, StressResponse, the integration
#include "kernels/periodic_cell.hpp"

namespace cohdem {

class CellControl {
 public:
  explicit CellControl(const CellControlSettings& settings) : settings_(settings) {}
  const CellControlSettings& settings() const { return settings_; }

  // First half of the step: half-kick of the rates with the stress at t, then the cell at
  // mid-step (shape and rates) and at the end of the step.
  void begin_step(CellState& cell, const double stress[2][2], const StressResponse& response, double dt,
                  PeriodicCell& mid, PeriodicCell& after) const;
  // Second half-kick, with the stress at t + dt.
  void end_step(CellState& cell, const double stress[2][2], const StressResponse& response, double dt) const;

 private:
  CellControlSettings settings_;
};

}  // namespace cohdem
