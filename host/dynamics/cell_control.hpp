#pragma once
// Motion of the periodic cell: fixed, at a prescribed strain rate, or stress-controlled by a
// Parrinello-Rahman-type equation  M d2L_a/dt2 = (A / L_a)(sigma_a - P) - M c dL_a/dt,
// with the strain-rate cap |dL_a/dt| / L_a <= eps_dot_max (MODEL.md section 4).
//
// The stress answers a change of the strain rates at once through the normal dashpots of the
// contacts (an affine compression rate is a closing rate of every contact), with a coefficient
// that dwarfs a light cell's mass: integrated explicitly, a cell lighter than about
// alpha_N r^2 dt / A per contact diverges. The kicks therefore take that part of the stress at
// the new strain rates (a 2x2 linear solve per half-kick, docs/NUMERICS.md "Stress control"),
// which is stable for any mass and has the massless cell as its limit.
#include "host/state/system_state.hpp"
#include "kernels/periodic_cell.hpp"

namespace cohdem {

struct CellControlSettings {
  enum class Mode { fixed, strain_rate, stress };
  Mode mode = Mode::fixed;
  double pressure = 0.0;               // imposed P (stress mode)
  double mass = 1.0;                   // M, conjugate to the lengths
  double damping = 0.0;                // c, rate of the optional viscous term
  double max_strain_rate = 1e300;      // eps_dot_max
  double strain_rate[2] = {0.0, 0.0};  // prescribed rates (strain_rate mode)
};

// How the stress of the last force evaluation depends on the strain rates it was taken with:
// A sigma_aa = virial_aa, d virial_aa / d eps_dot_b = -viscous[a][b] (StepTotals::viscous).
struct StressResponse {
  double viscous[2][2] = {{0, 0}, {0, 0}};
  double strain_rate[2] = {0, 0};  // the strain rates of that evaluation
};

class CellControl {
 public:
  explicit CellControl(const CellControlSettings& settings) : settings_(settings) {}
  const CellControlSettings& settings() const { return settings_; }

  // First half of the step: half-kick of the rates with the stress at t, then the cell at
  // mid-step (lengths and strain rates) and at the end of the step.
  void begin_step(CellState& cell, const double stress[2][2], const StressResponse& response, double dt,
                  PeriodicCell& mid, PeriodicCell& after) const;
  // Second half-kick, with the stress at t + dt.
  void end_step(CellState& cell, const double stress[2][2], const StressResponse& response, double dt) const;

 private:
  void half_kick(CellState& cell, const double stress[2][2], const StressResponse& response, double dt) const;
  void stress_kick(CellState& cell, const double stress[2][2], const StressResponse& response, double dt) const;
  CellControlSettings settings_;
};

// The cell as the kernels see it (lengths, strain rates) from its state.
PeriodicCell periodic_cell_of(const CellState& cell);

}  // namespace cohdem
