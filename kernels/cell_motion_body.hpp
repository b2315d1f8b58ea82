#pragma once
// The bodies of cell_motion.hpp's functions: compiled once in cell_motion.cpp on CPU backends,
// inline on CUDA (serial_shared.hpp).
#include "cell_motion.hpp"

namespace cohdem {
namespace cell_motion_detail {

// The length that turns the rate e_c into an edge velocity: L1 for e_1, L2 for e_2 and the shear
// (the top edge moves at shear L2).
KOKKOS_INLINE_FUNCTION double edge_length(const CellState& cell, int component) {
  return component == kCell11 ? cell.length[0] : cell.length[1];
}

// std::clamp's comparisons, callable on a device.
KOKKOS_INLINE_FUNCTION double clamped(double v, double lo, double hi) { return v < lo ? lo : (hi < v ? hi : v); }

// Solves m x = rhs over the n <= 3 components listed in `which` (m symmetric positive definite).
// Two components by the formula the isotropic control has always used, so that it rounds alike.
KOKKOS_INLINE_FUNCTION void solve_components(const double m[kCellComponents][kCellComponents],
                                             const double rhs[kCellComponents], const int which[kCellComponents], int n,
                                             double x[kCellComponents]) {
  if (n == 1) {
    const int i = which[0];
    x[i] = rhs[i] / m[i][i];
  } else if (n == 2) {
    const int i = which[0], j = which[1];
    const double det = m[i][i] * m[j][j] - m[i][j] * m[i][j];
    x[i] = (m[j][j] * rhs[i] - m[i][j] * rhs[j]) / det;
    x[j] = (m[i][i] * rhs[j] - m[i][j] * rhs[i]) / det;
  } else if (n == 3) {  // Cramer's rule with the cofactors of the symmetric matrix
    const double c00 = m[1][1] * m[2][2] - m[1][2] * m[1][2], c01 = m[0][2] * m[1][2] - m[0][1] * m[2][2],
                 c02 = m[0][1] * m[1][2] - m[0][2] * m[1][1], c11 = m[0][0] * m[2][2] - m[0][2] * m[0][2],
                 c12 = m[0][1] * m[0][2] - m[0][0] * m[1][2], c22 = m[0][0] * m[1][1] - m[0][1] * m[0][1];
    const double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    x[0] = (c00 * rhs[0] + c01 * rhs[1] + c02 * rhs[2]) / det;
    x[1] = (c01 * rhs[0] + c11 * rhs[1] + c12 * rhs[2]) / det;
    x[2] = (c02 * rhs[0] + c12 * rhs[1] + c22 * rhs[2]) / det;
  }
}

}  // namespace cell_motion_detail

// The half-kick of each stress-controlled component c, in rates e (h = dt / 2),
//   (M l_c^2 / h) (e'_c - e_c) = A (sigma_c - sigma_imposed,c) - sum_d W_cd (e'_d - e_meas,d) - M c l_c^2 e_c,
// sigma being the stress measured at the rates e_meas and W = StressResponse::viscous; the
// rate-controlled components take their prescribed rates, which enter the others' balance
// through W. Without contacts (W = 0) it is the explicit kick; with M -> 0 the new rates are
// those at which the stress equals its imposed value (a massless cell), which both half-kicks of
// a step then agree on.
COHDEM_SERIAL void cell_half_kick(const CellControlSettings& settings, CellState& cell, const double stress[2][2],
                                  const StressResponse& response, double dt) {
  using namespace cell_motion_detail;
  const double h = 0.5 * dt;
  const double area = cell.length[0] * cell.length[1];
  const auto& w = response.viscous;
  double e_new[kCellComponents] = {0, 0, 0}, rhs[kCellComponents] = {0, 0, 0};
  double m[kCellComponents][kCellComponents] = {};
  int which[kCellComponents], n = 0;
  for (int c = 0; c < kCellComponents; ++c) {
    if (!settings.stress_controlled(c)) {
      e_new[c] = settings.rate[c];
      continue;
    }
    which[n++] = c;
    const double l = edge_length(cell, c), e = cell_rate(cell, c);
    const double diag = settings.mass * l * l / h;
    rhs[c] = diag * e + area * (stress_component(stress, c) - settings.stress[c]) -
             settings.mass * settings.damping * l * l * e;
    for (int d = 0; d < kCellComponents; ++d) {
      rhs[c] += w[c][d] * response.rate[d];
      m[c][d] = (c == d ? diag : 0.0) + w[c][d];
    }
  }
  for (int k = 0; k < n; ++k)
    for (int d = 0; d < kCellComponents; ++d)
      if (!settings.stress_controlled(d)) rhs[which[k]] -= w[which[k]][d] * e_new[d];
  solve_components(m, rhs, which, n, e_new);
  const double cap = settings.max_strain_rate;
  for (int a = 0; a < 2; ++a) {
    if (settings.stress_controlled(a)) {
      const double edge_cap = cap * cell.length[a];
      cell.rate[a] = clamped(e_new[a] * cell.length[a], -edge_cap, edge_cap);
    } else {
      cell.rate[a] = e_new[a] * cell.length[a];
    }
  }
  cell.shear_rate = settings.stress_controlled(kCell12) ? clamped(e_new[kCell12], -cap, cap) : e_new[kCell12];
}

COHDEM_SERIAL void cell_begin_step(const CellControlSettings& settings, CellState& cell, const double stress[2][2],
                                   const StressResponse& response, double dt, PeriodicCell& mid, PeriodicCell& after) {
  cell_half_kick(settings, cell, stress, response, dt);
  const double l1_start = cell.length[0];
  for (int a = 0; a < 2; ++a) {
    const double l_mid = cell.length[a] + 0.5 * dt * cell.rate[a];
    mid.length[a] = l_mid;
    mid.strain_rate[a] = cell.rate[a] / l_mid;
    cell.length[a] += dt * cell.rate[a];
    after.length[a] = cell.length[a];
    after.strain_rate[a] = mid.strain_rate[a];
  }
  // dh/dt = L h gives d tilt / dt = shear L2 + e_1 tilt, that is d(tilt / L1)/dt = shear L2 / L1:
  // the tilt advances as the fraction tilt / L1, which a re-mapping shifts by a whole number, so
  // that a re-mapped cell and the cell it replaces stay the same to rounding. Zero, and the tilt
  // stays 0, without shear.
  if (cell.shear_rate != 0.0 || cell.tilt != 0.0) {
    const double fraction = cell.tilt / l1_start, advance = dt * cell.shear_rate * mid.length[1] / mid.length[0];
    mid.tilt = (fraction + 0.5 * advance) * mid.length[0];
    cell.tilt = (fraction + advance) * cell.length[0];
  }
  after.tilt = cell.tilt;
  mid.shear_rate = after.shear_rate = cell.shear_rate;
}

}  // namespace cohdem
