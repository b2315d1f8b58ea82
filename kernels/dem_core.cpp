#include "dem_core.hpp"

#include <cmath>

#include "integrator.hpp"
#include "pair_forces.hpp"

namespace cohdem {
namespace {

const std::vector<bool> kPairIsMax(kPairSlots, false);
// The particle columns taken as maxima; all others are sums.
std::vector<bool> particle_max_columns() {
  std::vector<bool> is_max(kParticleSlots, false);
  is_max[kMaxForce2] = is_max[kMaxTorque] = is_max[kMaxDisplacement2] = true;
  return is_max;
}
const std::vector<bool> kParticleIsMax = particle_max_columns();

}  // namespace

DemCore::DemCore(const ContactParams& params, const NeighborSettings& neighbors)
    : params_(params), neighbors_(neighbors) {}

void DemCore::set_contacts(const ContactSnapshot& contacts) {
  copy_to_device(contacts, particles_.size(), contacts_);
  list_valid_ = false;
}

void DemCore::ensure_partials() {
  const int pair_chunks = std::max(1, chunk_count(contacts_.size()));
  if (int(pair_partials_.extent(0)) != pair_chunks) {
    pair_partials_ = PartialsView("pair_partials", pair_chunks, kPairSlots);
  }
  const int particle_chunks = std::max(1, chunk_count(particles_.size()));
  if (int(particle_partials_.extent(0)) != particle_chunks) {
    particle_partials_ = PartialsView("particle_partials", particle_chunks, kParticleSlots);
  }
}

StepTotals DemCore::evaluate(const PeriodicCell& cell, double increment_dt) {
  pack_kinematics(particles_);
  return forces_and_kick(increment_dt, cell, cell, 0.0, /*kick=*/false);
}

StepTotals DemCore::step(double dt, const PeriodicCell& mid, const PeriodicCell& after) {
  ensure_partials();
  double max_displacement = 0.0;
  if (list_valid_) {
    kick_and_drift(particles_, dt, mid, after, neighbors_.reference_position(), local_damping_, particle_partials_);
    max_displacement = std::sqrt(combine_partials(particle_partials_, kParticleIsMax)[kMaxDisplacement2]);
  } else {
    Vec2View s_now("s_now", particles_.size());
    Kokkos::deep_copy(s_now, particles_.reduced_position());
    kick_and_drift(particles_, dt, mid, after, s_now, local_damping_, particle_partials_);
  }
  const StepTotals totals = forces_and_kick(dt, after, mid, max_displacement, /*kick=*/true);
  if (local_damping_ > 0.0 && totals.mass > 0.0) {
    remove_velocity(particles_, totals.momentum[0] / totals.mass, totals.momentum[1] / totals.mass);
  }
  return totals;
}

StepTotals DemCore::forces_and_kick(double dt, const PeriodicCell& cell, const PeriodicCell& mid,
                                    double max_displacement, bool kick) {
  if (!list_valid_ || neighbors_.needs_rebuild(max_displacement, cell)) {
    Contacts rebuilt;
    neighbors_.build(particles_, cell, contacts_, rebuilt);
    contacts_ = rebuilt;
    compute_pair_constants(params_, particles_, contacts_);
    list_valid_ = true;
  }
  ensure_partials();
  // Positions at the end of the step; strain rates of the step for the affine relative velocity.
  PeriodicCell at_end = cell;
  at_end.strain_rate[0] = mid.strain_rate[0];
  at_end.strain_rate[1] = mid.strain_rate[1];
  compute_pair_forces(params_, particles_, contacts_, at_end, dt, pair_partials_, pair_loop_);
  gather_and_kick(particles_, contacts_, kick ? dt : 0.0, mid, local_damping_, particle_partials_);

  StepTotals t;
  if (contacts_.size() > 0) {
    const std::vector<double> pairs = combine_partials(pair_partials_, kPairIsMax);
    t.interacting = int(pairs[kInteracting]);
    t.touching = int(pairs[kTouching]);
  }
  const std::vector<double> parts = combine_partials(particle_partials_, kParticleIsMax);
  t.kinetic_translation = parts[kKineticTranslation];
  t.kinetic_rotation = parts[kKineticRotation];
  t.free_rotation = parts[kFreeRotation];
  t.virial[0][0] = parts[kVirialXX];
  t.virial[0][1] = parts[kVirialXY];
  t.virial[1][0] = parts[kVirialYX];
  t.virial[1][1] = parts[kVirialYY];
  t.max_force = std::sqrt(parts[kMaxForce2]);
  t.max_torque = parts[kMaxTorque];
  t.momentum[0] = parts[kMomentumX];
  t.momentum[1] = parts[kMomentumY];
  t.mass = parts[kMass];
  return t;
}

}  // namespace cohdem
