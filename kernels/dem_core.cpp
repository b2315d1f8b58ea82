#include "dem_core.hpp"

#include <cmath>

#include "batched_launch.hpp"
#include "integrator.hpp"
#include "pair_forces.hpp"

namespace cohdem {
namespace {

// The largest displacement since the last build, of the kick-and-drift's chunk partials.
double max_displacement_of(const PartialsView& particle_partials) {
  const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particle_partials);
  return std::sqrt(combined_column(h, kMaxDisplacement2, true));
}

}  // namespace

DemCore::DemCore(const ContactParams& params, const NeighborSettings& neighbors)
    : params_(params), neighbors_(neighbors) {}

void DemCore::set_contacts(const ContactSnapshot& contacts) {
  copy_to_device(contacts, particles_.size(), contacts_);
  list_valid_ = false;
}

void DemCore::shift_images(int k) {
  Vec2View s = particles_.reduced_position();
  const double shift = k;
  Kokkos::parallel_for(
      "cohdem::shift_images", Kokkos::RangePolicy<ExecSpace>(0, particles_.size()),
      KOKKOS_LAMBDA(int i) { s(i, 0) = fold_reduced(s(i, 0) + shift * s(i, 1)); });
  pack_kinematics(particles_);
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
  StepTotals totals;
  std::exception_ptr error;
  forces_and_kick({ForceRequest{this, increment_dt, cell, cell, 0.0, &totals, &error}}, /*kick=*/false);
  if (error) std::rethrow_exception(error);
  return totals;
}

StepTotals DemCore::step(double dt, const PeriodicCell& mid, const PeriodicCell& after) {
  std::vector<StepRequest> one(1);
  one[0].core = this;
  one[0].dt = dt;
  one[0].mid = mid;
  one[0].after = after;
  step_together(one);
  if (one[0].error) std::rethrow_exception(one[0].error);
  return one[0].totals;
}

void DemCore::step_together(std::vector<StepRequest>& requests) {
  std::vector<KickAndDriftKernel> drifts;
  std::vector<int> chunks;
  for (const StepRequest& r : requests) {
    if (r.drifted) continue;
    DemCore& c = *r.core;
    c.ensure_partials();
    Vec2View s_ref = c.neighbors_.reference_position();
    if (!c.list_valid_) {  // no list yet: the displacement is measured from here, and unused
      s_ref = Vec2View("s_now", c.particles_.size());
      Kokkos::deep_copy(s_ref, c.particles_.reduced_position());
    }
    drifts.push_back(
        kick_and_drift_kernel(c.particles_, r.dt, r.mid, r.after, s_ref, c.local_damping_, c.particle_partials_));
    chunks.push_back(chunk_count(c.particles_.size()));
  }
  if (!drifts.empty()) launch_batched("cohdem::kick_and_drift", drifts, chunks);

  std::vector<ForceRequest> forces;
  for (StepRequest& r : requests) {
    DemCore& c = *r.core;
    const double max_displacement =
        r.drifted ? r.max_displacement : c.list_valid_ ? max_displacement_of(c.particle_partials_) : 0.0;
    forces.push_back({&c, r.dt, r.after, r.mid, max_displacement, &r.totals, &r.error});
  }
  forces_and_kick(forces, /*kick=*/true);

  std::vector<RemoveVelocityKernel> removals;
  chunks.clear();
  for (const StepRequest& r : requests) {
    const DemCore& c = *r.core;
    if (!r.error && c.local_damping_ > 0.0 && r.totals.mass > 0.0) {
      removals.push_back(remove_velocity_kernel(c.particles_, r.totals.momentum[0] / r.totals.mass,
                                                r.totals.momentum[1] / r.totals.mass));
      chunks.push_back(chunk_count(c.particles_.size()));
    }
  }
  if (!removals.empty()) launch_batched("cohdem::remove_drift", removals, chunks);
}

void DemCore::rebuild_if_needed(double max_displacement, const PeriodicCell& cell) {
  if (!list_valid_ || neighbors_.needs_rebuild(max_displacement, cell)) {
    Contacts rebuilt;
    neighbors_.build(particles_, cell, contacts_, rebuilt);
    contacts_ = rebuilt;
    compute_pair_constants(params_, particles_, contacts_);
    list_valid_ = true;
  }
  ensure_partials();
}

void DemCore::adopt_team_list(int k, int pairs, const PeriodicCell& cell) {
  Contacts adopted;
  copy_list_prefix(team_lists_.list(k), pairs, adopted);
  contacts_ = adopted;
  neighbors_.note_build(cell);
  ensure_partials();
}

void DemCore::forces_and_kick(const std::vector<ForceRequest>& all, bool kick) {
  std::vector<ForceRequest> requests;  // those whose list could be built
  for (const ForceRequest& r : all) {
    try {
      r.core->rebuild_if_needed(r.max_displacement, r.cell);
      requests.push_back(r);
    } catch (...) {
      *r.error = std::current_exception();
    }
  }
  // One pair launch per contact law and pair loop among the samples.
  std::vector<bool> launched(requests.size(), false);
  for (size_t first = 0; first < requests.size(); ++first) {
    if (launched[first]) continue;
    const DemCore& lead = *requests[first].core;
    std::vector<PairJob> jobs;
    for (size_t k = first; k < requests.size(); ++k) {
      DemCore& c = *requests[k].core;
      if (launched[k] || c.params_ != lead.params_ || c.pair_loop_ != lead.pair_loop_) continue;
      launched[k] = true;
      // Positions at the end of the step; strain rates of the step for the affine relative velocity.
      PeriodicCell at_end = requests[k].cell;
      at_end.take_rates_of(requests[k].mid);
      jobs.push_back(PairJob{&c.particles_, &c.contacts_, at_end, requests[k].dt, c.pair_partials_});
    }
    compute_pair_forces(lead.params_, jobs, lead.pair_loop_);
  }
  std::vector<GatherAndKickKernel> gathers;
  std::vector<int> chunks;
  for (const ForceRequest& r : requests) {
    DemCore& c = *r.core;
    gathers.push_back(gather_and_kick_kernel(c.particles_, c.contacts_, kick ? r.dt : 0.0, r.mid, c.local_damping_,
                                             c.particle_partials_));
    chunks.push_back(chunk_count(c.particles_.size()));
  }
  launch_batched("cohdem::gather_and_kick", gathers, chunks);
  for (const ForceRequest& r : requests) *r.totals = r.core->read_totals();
}

StepTotals DemCore::read_totals() const {
  const auto pairs = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), pair_partials_);
  const auto particles = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), particle_partials_);
  return totals_of_partials(pairs, chunk_count(contacts_.size()), particles);
}

}  // namespace cohdem
