#include "host/dynamics/cell_control.hpp"

#include <algorithm>

namespace cohdem {

PeriodicCell periodic_cell_of(const CellState& cell) {
  PeriodicCell c;
  for (int a = 0; a < 2; ++a) {
    c.length[a] = cell.length[a];
    c.strain_rate[a] = cell.rate[a] / cell.length[a];
  }
  return c;
}

void CellControl::half_kick(CellState& cell, const double stress[2][2], double dt) const {
  using Mode = CellControlSettings::Mode;
  const double area = cell.length[0] * cell.length[1];
  for (int a = 0; a < 2; ++a) {
    switch (settings_.mode) {
      case Mode::fixed: cell.rate[a] = 0.0; break;
      case Mode::strain_rate: cell.rate[a] = settings_.strain_rate[a] * cell.length[a]; break;
      case Mode::stress: {
        const double drive = area / cell.length[a] * (stress[a][a] - settings_.pressure) / settings_.mass;
        cell.rate[a] += 0.5 * dt * (drive - settings_.damping * cell.rate[a]);
        const double cap = settings_.max_strain_rate * cell.length[a];
        cell.rate[a] = std::clamp(cell.rate[a], -cap, cap);
        break;
      }
    }
  }
}

void CellControl::begin_step(CellState& cell, const double stress[2][2], double dt, PeriodicCell& mid,
                             PeriodicCell& after) const {
  half_kick(cell, stress, dt);
  for (int a = 0; a < 2; ++a) {
    const double l_mid = cell.length[a] + 0.5 * dt * cell.rate[a];
    mid.length[a] = l_mid;
    mid.strain_rate[a] = cell.rate[a] / l_mid;
    cell.length[a] += dt * cell.rate[a];
    after.length[a] = cell.length[a];
    after.strain_rate[a] = mid.strain_rate[a];
  }
}

void CellControl::end_step(CellState& cell, const double stress[2][2], double dt) const { half_kick(cell, stress, dt); }

}  // namespace cohdem
