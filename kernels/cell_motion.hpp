#pragma once
// The periodic cell's state and the integration of its equation of motion under the stress
// control of host/dynamics/cell_control.hpp (which explains the equation and owns the settings).
// The arithmetic lives here, below the host layer, because the team path (team_steps.hpp) steps
// the cell inside its kernel with the same functions the host calls (serial_shared.hpp).
#include "periodic_cell.hpp"
#include "serial_shared.hpp"

namespace cohdem {

// The cell h = [[L1, tilt], [0, L2]] and its rates (periodic_cell.hpp).
struct CellState {
  double length[2] = {1.0, 1.0};
  double rate[2] = {0.0, 0.0};  // dL_a/dt
  double tilt = 0.0;            // h_12, within +-L1/2
  double shear_rate = 0.0;      // (dh/dt h^-1)_12
};

// The cell as the kernels see it (shape, rates) from its state.
KOKKOS_INLINE_FUNCTION PeriodicCell periodic_cell_of(const CellState& cell) {
  PeriodicCell c;
  for (int a = 0; a < 2; ++a) {
    c.length[a] = cell.length[a];
    c.strain_rate[a] = cell.rate[a] / cell.length[a];
  }
  c.tilt = cell.tilt;
  c.shear_rate = cell.shear_rate;
  return c;
}

// The cell's controlled components, in Voigt order.
enum CellComponent { kCell11, kCell22, kCell12, kCellComponents };

struct CellControlSettings {
  enum class Control { rate, stress };
  Control control[kCellComponents] = {Control::rate, Control::rate, Control::rate};
  double stress[kCellComponents] = {0.0, 0.0, 0.0};  // imposed sigma_c, where stress-controlled
  double rate[kCellComponents] = {0.0, 0.0, 0.0};    // prescribed e_c, where rate-controlled
  double mass = 1.0;                                 // M
  double damping = 0.0;                              // c, rate of the optional viscous term
  double max_strain_rate = 1e300;                    // eps_dot_max

  // A cell at rest (every component at rate 0).
  static CellControlSettings fixed() { return {}; }
  // sigma_11 = sigma_22 = P, no shear: the isotropic program's control.
  static CellControlSettings isotropic(double pressure);
  KOKKOS_INLINE_FUNCTION bool stress_controlled(int c) const { return control[c] == Control::stress; }
  // True with `pressure` set when the normal components are both imposed at one stress and the
  // shear is held: the isotropic control.
  bool isotropic_pressure(double& pressure) const;
  // The shear held at rate 0: a cell that starts rectangular stays so.
  bool keeps_rectangle() const { return !stress_controlled(kCell12) && rate[kCell12] == 0.0; }
};

// How the stress of the last force evaluation depends on the rates it was taken with:
// A sigma_c = virial_c, d virial_c / d e_d = -viscous[c][d] (StepTotals::viscous).
struct StressResponse {
  double viscous[kCellComponents][kCellComponents] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double rate[kCellComponents] = {0, 0, 0};  // the rates of that evaluation
};

// The rates e_c of a cell state, and the stress component sigma_c (the symmetric part for 12).
KOKKOS_INLINE_FUNCTION double cell_rate(const CellState& cell, int component) {
  return component == kCell12 ? cell.shear_rate : cell.rate[component] / cell.length[component];
}
KOKKOS_INLINE_FUNCTION double stress_component(const double stress[2][2], int component) {
  return component == kCell12 ? 0.5 * (stress[0][1] + stress[1][0]) : stress[component][component];
}

// The stress of a force evaluation, virial / area of the cell `cell`.
KOKKOS_INLINE_FUNCTION void stress_of_virial(const double virial[2][2], const CellState& cell, double stress[2][2]) {
  const double area = cell.length[0] * cell.length[1];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) stress[a][b] = virial[a][b] / area;
}

// The response of that stress to the rates it was evaluated at (`evaluated`'s), from the
// dashpots' share `viscous` (StepTotals::viscous).
KOKKOS_INLINE_FUNCTION StressResponse response_at(const double viscous[3][3], const PeriodicCell& evaluated) {
  StressResponse r;
  for (int c = 0; c < kCellComponents; ++c) {
    r.rate[c] = c == kCell12 ? evaluated.shear_rate : evaluated.strain_rate[c];
    for (int d = 0; d < kCellComponents; ++d) r.viscous[c][d] = viscous[c][d];
  }
  return r;
}

// One half-kick of the rates with the stress `stress` (measured with `response`), over a step dt.
COHDEM_SERIAL void cell_half_kick(const CellControlSettings& settings, CellState& cell, const double stress[2][2],
                                  const StressResponse& response, double dt);
// The first half of a step: the half-kick, then the cell at mid-step (shape and rates) and at
// the end of the step.
COHDEM_SERIAL void cell_begin_step(const CellControlSettings& settings, CellState& cell, const double stress[2][2],
                                   const StressResponse& response, double dt, PeriodicCell& mid, PeriodicCell& after);

}  // namespace cohdem

#if defined(COHDEM_SERIAL_INLINE)
#include "cell_motion_body.hpp"
#endif
