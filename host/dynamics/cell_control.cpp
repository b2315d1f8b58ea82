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

// The half-kick M L_a (r'_a - r_a) / h = A (sigma_aa - P) - M c L_a r_a in strain rates
// e = r / L, with the dashpots' share of the stress taken at the new rates:
//   (M L_a^2 / h) (e'_a - e_a) = A (sigma_aa - P) - sum_b W_ab (e'_b - e_meas_b) - M c L_a^2 e_a,
// sigma being the stress measured at the rates e_meas and W = StressResponse::viscous. Without
// contacts (W = 0) it is the explicit kick; with M -> 0 the new rates are those at which the
// stress equals P (a massless cell), which both half-kicks of a step then agree on.
void CellControl::stress_kick(CellState& cell, const double stress[2][2], const StressResponse& response,
                              double dt) const {
  const double h = 0.5 * dt;
  const double area = cell.length[0] * cell.length[1];
  const auto& w = response.viscous;
  double diag[2], rhs[2], e[2];
  for (int a = 0; a < 2; ++a) {
    const double l = cell.length[a];
    e[a] = cell.rate[a] / l;
    diag[a] = settings_.mass * l * l / h;
    rhs[a] =
        diag[a] * e[a] + area * (stress[a][a] - settings_.pressure) - settings_.mass * settings_.damping * l * l * e[a];
    for (int b = 0; b < 2; ++b) rhs[a] += w[a][b] * response.strain_rate[b];
  }
  const double m00 = diag[0] + w[0][0], m11 = diag[1] + w[1][1], m01 = w[0][1];
  const double det = m00 * m11 - m01 * m01;  // > 0: M > 0 and W positive semi-definite
  const double e_new[2] = {(m11 * rhs[0] - m01 * rhs[1]) / det, (m00 * rhs[1] - m01 * rhs[0]) / det};
  for (int a = 0; a < 2; ++a) {
    const double cap = settings_.max_strain_rate * cell.length[a];
    cell.rate[a] = std::clamp(e_new[a] * cell.length[a], -cap, cap);
  }
}

void CellControl::half_kick(CellState& cell, const double stress[2][2], const StressResponse& response,
                            double dt) const {
  using Mode = CellControlSettings::Mode;
  switch (settings_.mode) {
    case Mode::fixed:
      for (int a = 0; a < 2; ++a) cell.rate[a] = 0.0;
      break;
    case Mode::strain_rate:
      for (int a = 0; a < 2; ++a) cell.rate[a] = settings_.strain_rate[a] * cell.length[a];
      break;
    case Mode::stress: stress_kick(cell, stress, response, dt); break;
  }
}

void CellControl::begin_step(CellState& cell, const double stress[2][2], const StressResponse& response, double dt,
                             PeriodicCell& mid, PeriodicCell& after) const {
  half_kick(cell, stress, response, dt);
  for (int a = 0; a < 2; ++a) {
    const double l_mid = cell.length[a] + 0.5 * dt * cell.rate[a];
    mid.length[a] = l_mid;
    mid.strain_rate[a] = cell.rate[a] / l_mid;
    cell.length[a] += dt * cell.rate[a];
    after.length[a] = cell.length[a];
    after.strain_rate[a] = mid.strain_rate[a];
  }
}

void CellControl::end_step(CellState& cell, const double stress[2][2], const StressResponse& response,
                           double dt) const {
  half_kick(cell, stress, response, dt);
}

}  // namespace cohdem
