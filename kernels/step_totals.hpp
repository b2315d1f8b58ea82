#pragma once
// The totals of one step, summed from the per-chunk partials of its kernels in chunk order
// (chunk_sums.hpp): on the host after a device-wide step, inside the team of a team step
// (team_steps.hpp), the same sums in the same order.
#include "chunk_sums.hpp"
#include "device_math.hpp"

namespace cohdem {

// Deterministic totals of one force evaluation (and of the kick that follows it).
struct StepTotals {
  double virial[2][2] = {{0, 0}, {0, 0}};  // sum over pairs of F_ij^a r_ij^b
  // How the virial answers a change of the cell's rates within a step, through the normal
  // dashpots of the contacts: over the components c = (xx, yy, xy) of the virial and the rates
  // d = (e1, e2, shear) of PeriodicCell, d virial_c / d rate_d = -viscous[c][d], the sum over
  // contacts of alpha_N q_c q_d / |r|^2 with q = (r_x^2, r_y^2, r_x r_y), a symmetric matrix
  // (host/dynamics/cell_control.hpp treats it implicitly).
  double viscous[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double kinetic_translation = 0.0, kinetic_rotation = 0.0;
  double free_rotation = 0.0;  // rotational energy of disks without any interacting pair
  double max_force = 0.0, max_torque = 0.0;
  double momentum[2] = {0.0, 0.0}, mass = 0.0;  // after the kick, relative to the affine flow
  int interacting = 0;                          // pairs with h < D0 (contacts and distant attractions)
  int touching = 0;                             // contacts, h < 0
};

// The particle columns taken as maxima; all others are sums.
KOKKOS_INLINE_FUNCTION bool particle_slot_is_max(int column) {
  return column == kMaxForce2 || column == kMaxTorque || column == kMaxDisplacement2;
}

// The totals from a step's pair and particle partials (host or device Views): the pair counts of
// the first `pair_rows` rows, one a pair chunk (none for an empty list, whose one row is never
// written; the team path's room for more pairs has more rows).
template <class PairView, class ParticleView>
KOKKOS_INLINE_FUNCTION StepTotals totals_of_partials(const PairView& pair, int pair_rows,
                                                     const ParticleView& particle) {
  StepTotals t;
  t.interacting = int(combined_column(pair, kInteracting, false, pair_rows));
  t.touching = int(combined_column(pair, kTouching, false, pair_rows));
  const auto sum = [&](int column) { return combined_column(particle, column, particle_slot_is_max(column)); };
  t.kinetic_translation = sum(kKineticTranslation);
  t.kinetic_rotation = sum(kKineticRotation);
  t.free_rotation = sum(kFreeRotation);
  t.virial[0][0] = sum(kVirialXX);
  t.virial[0][1] = sum(kVirialXY);
  t.virial[1][0] = sum(kVirialYX);
  t.virial[1][1] = sum(kVirialYY);
  t.viscous[0][0] = sum(kViscousXX);
  t.viscous[0][1] = t.viscous[1][0] = sum(kViscousXY);
  t.viscous[1][1] = sum(kViscousYY);
  t.viscous[0][2] = t.viscous[2][0] = sum(kViscousXXShear);
  t.viscous[1][2] = t.viscous[2][1] = sum(kViscousYYShear);
  t.viscous[2][2] = sum(kViscousXY);
  t.max_force = dm::sqrt(sum(kMaxForce2));
  t.max_torque = sum(kMaxTorque);
  t.momentum[0] = sum(kMomentumX);
  t.momentum[1] = sum(kMomentumY);
  t.mass = sum(kMass);
  return t;
}

}  // namespace cohdem
