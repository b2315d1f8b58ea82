#pragma once
// Per-chunk partial results of the step kernels, summed on the host in chunk order: the totals
// are then bitwise independent of the number of threads.
#include <vector>

#include "device_math.hpp"
#include "kokkos_types.hpp"

namespace cohdem {

// Columns of the pair-chunk partials.
enum PairSlot { kInteracting, kTouching, kPairSlots };
// Columns of the particle-chunk partials.
// The virial is summed per disk over its first-index pairs, so that it does not depend on which
// non-interacting pairs the Verlet list happens to hold.
enum ParticleSlot {
  kKineticTranslation,
  kKineticRotation,
  kFreeRotation,
  kVirialXX,
  kVirialXY,
  kVirialYX,
  kVirialYY,
  kViscousXX,  // the contacts' affine viscous compliance (StepTotals::viscous)
  kViscousXY,
  kViscousYY,
  kViscousXXShear,  // the shear's rows (rx^3 ry, rx ry^3)
  kViscousYYShear,
  kMaxForce2,
  kMaxTorque,
  kMaxDisplacement2,
  kMomentumX,
  kMomentumY,
  kMass,
  kParticleSlots
};

using PartialsView = Kokkos::View<double**, Kokkos::LayoutRight, MemSpace>;

// Column `column` of the first `rows` rows of `partials` (all of them by default) combined in row
// order from 0: a sum, or the maximum.
template <class View>
KOKKOS_INLINE_FUNCTION double combined_column(const View& partials, int column, bool is_max, int rows = -1) {
  double total = 0.0;
  const int n = rows < 0 ? int(partials.extent(0)) : rows;
  for (int r = 0; r < n; ++r)
    total = is_max ? dm::max(total, partials(r, column)) : total + partials(r, column);
  return total;
}

// Sums (or takes the max of, per column) the rows of a partials view in row order.
std::vector<double> combine_partials(const PartialsView& partials, const std::vector<bool>& is_max);

}  // namespace cohdem
