#include "host/dynamics/cell_control.hpp"

namespace cohdem {

CellControlSettings CellControlSettings::isotropic(double pressure) {
  CellControlSettings s;
  for (int c : {kCell11, kCell22}) {
    s.control[c] = Control::stress;
    s.stress[c] = pressure;
  }
  return s;
}

bool CellControlSettings::isotropic_pressure(double& pressure) const {
  if (!stress_controlled(kCell11) || !stress_controlled(kCell22) || stress[kCell11] != stress[kCell22] ||
      stress_controlled(kCell12) || rate[kCell12] != 0.0)
    return false;
  pressure = stress[kCell11];
  return true;
}

// The integration itself is kernels/cell_motion.hpp's, which the team path calls too.
void CellControl::begin_step(CellState& cell, const double stress[2][2], const StressResponse& response, double dt,
                             PeriodicCell& mid, PeriodicCell& after) const {
  cell_begin_step(settings_, cell, stress, response, dt, mid, after);
}

void CellControl::end_step(CellState& cell, const double stress[2][2], const StressResponse& response,
                           double dt) const {
  cell_half_kick(settings_, cell, stress, response, dt);
}

}  // namespace cohdem
