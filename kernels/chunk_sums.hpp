#pragma once
// Per-chunk partial results of the step kernels, summed on the host in chunk order: the totals
// are then bitwise independent of the number of threads.
#include <vector>

#include "kokkos_types.hpp"

namespace cohdem {

// Columns of the partials of the pair kernel (one row per chunk of first disks).
enum PairSlot { kInteracting, kTouching, kVirialXX, kVirialXY, kVirialYX, kVirialYY, kPairSlots };
// Columns of the particle-chunk partials.
enum ParticleSlot { kKineticTranslation, kKineticRotation, kFreeRotation, kMaxForce2, kMaxTorque,
                    kMaxDisplacement2, kParticleSlots };

using PartialsView = Kokkos::View<double**, Kokkos::LayoutRight, MemSpace>;

// Sums (or takes the max of, per column) the rows of a partials view in row order.
std::vector<double> combine_partials(const PartialsView& partials, const std::vector<bool>& is_max);

}  // namespace cohdem
