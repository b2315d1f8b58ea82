#include "team_steps.hpp"

#include <algorithm>
#include <chrono>

#include "dem_core.hpp"
#include "features.hpp"
#include "integrator_kernels.hpp"
#include "pair_lanes.hpp"
#include "team_rebuild.hpp"
#include "team_size_choice.hpp"

namespace cohdem {

int team_path_max_disks() {
#if defined(KOKKOS_ENABLE_CUDA)
  // A sample of a team is stepped by one multiprocessor: beyond a few tens of thousands of disks
  // the device-wide kernels, which spread one sample over the whole device, are the faster.
  return 20000;
#else
  // On CPU threads the team path does the device-wide path's work with fewer fork-joins and no
  // host round trips: never slower (docs/PERFORMANCE.md, "The team path").
  return 1 << 30;
#endif
}

namespace {

KOKKOS_INLINE_FUNCTION bool finite(double x) { return x - x == 0.0; }

// What check_finite_step (host/state/finite_watchdog.hpp) reads after each step.
KOKKOS_INLINE_FUNCTION bool step_is_finite(const StepTotals& t, const CellState& c, const double (&stress)[2][2]) {
  return finite(t.kinetic_translation) && finite(t.kinetic_rotation) && finite(t.max_force) && finite(t.max_torque) &&
         finite(t.virial[0][0]) && finite(t.virial[0][1]) && finite(t.virial[1][0]) && finite(t.virial[1][1]) &&
         finite(t.momentum[0]) && finite(t.momentum[1]) && finite(c.length[0]) && finite(c.length[1]) &&
         finite(c.rate[0]) && finite(c.rate[1]) && finite(c.tilt) && finite(c.shear_rate) && finite(stress[0][0]) &&
         finite(stress[1][1]);
}

// One sample of a team launch: its step kernels, as the device-wide path builds them, and its
// request.
template <class Law>
struct TeamSample {
  TeamBarrier barrier;
  KickAndDriftKernel drift;
  PairForceKernel<Law> pairs;
  GatherAndKickKernel gather;
  RemoveVelocityKernel removal;
  PartialsView pair_partials, particle_partials;
  int disk_chunks = 0;
  ListArrays list;  // the sample's list at the start
  PeriodicCell list_cell;  // the cell of its build
  double skin = 0.0, local_damping = 0.0;
  // The builds inside the team (team_rebuild.hpp), when `builds` is set: into the lists of
  // TeamLists in turn, each with its step kernels (over the capacity's pairs, the count set at
  // the build) and the pair partials of its chunks.
  bool builds = false;
  TeamBuild<Law> build;
  PairForceKernel<Law> pairs_on[2];
  GatherAndKickKernel gather_on[2];
  PartialsView build_partials;
  TeamRequest request;
  // Out: the last list the team built (-1: none) and its pair count.
  int built = -1, built_pairs = 0;
};

// Every thread of a team keeps its own copy of the sample's kernels and state, and runs the
// serial parts of a step (the cell's motion, the rebuild test, the totals) itself, on the same
// inputs with the same functions, so that all agree bit for bit: three barriers a step (after
// the drift, the pairs and the gather), not one around each serial part. Each thread takes the
// same chunks in every phase of the same count (first_chunk), so a thread's velocity removal and
// next drift touch only disks it owns, and need no barrier between them.
template <class Law>
struct TeamStepKernel {
  Kokkos::View<TeamSample<Law>*, MemSpace> samples;

  KOKKOS_INLINE_FUNCTION void operator()(const TeamMember& team) const {
    TeamSample<Law>& shared = samples(team.league_rank());
    KickAndDriftKernel drift = shared.drift;
    PairForceKernel<Law> pairs = shared.pairs;
    GatherAndKickKernel gather = shared.gather;
    RemoveVelocityKernel removal = shared.removal;
    TeamRequest q = shared.request;
    // The list stepped from: the sample's, then each one built here.
    ListArrays list = shared.list;
    PeriodicCell list_cell = shared.list_cell;
    PartialsView pair_partials = shared.pair_partials;
    int built = -1;
    const int rank = team.team_rank(), size = team.team_size();
    const int d0 = first_chunk(shared.disk_chunks, rank, size), d1 = first_chunk(shared.disk_chunks, rank + 1, size);
    TeamSync sync(team, shared.barrier);
    for (int k = 0; k < q.max_steps; ++k) {
      // Simulation::begin_step: the cell's first half-kick and its mid- and end-of-step shapes.
      cell_begin_step(q.control, q.cell, q.stress, q.response, q.dt, q.mid, q.after);
      drift.mid = q.mid;
      drift.after = q.after;
      drift.sheared = q.mid.tilt != 0.0 || q.mid.shear_rate != 0.0;
      for (int c = d0; c < d1; ++c) drift(c);
      sync();
      // DemCore::forces_and_kick: the rebuild test, then the pair forces at the end of the step.
      q.max_displacement = dm::sqrt(combined_column(shared.particle_partials, kMaxDisplacement2, true));
      if (rebuild_needed(q.max_displacement, q.after, list_cell, shared.build.cutoff, shared.skin)) {
        const int to = built == 0 ? 1 : 0;
        const int listed = shared.builds ? team_build(shared.build, q.after, list, to, sync) : -1;
        if (listed < 0) {
          q.stop = TeamStop::kRebuild;
          break;
        }
        built = to;
        list = shared.build.lists[to];
        list.size = listed;
        list_cell = q.after;
        pairs = shared.pairs_on[to];
        pairs.n_pairs = listed;
        gather = shared.gather_on[to];
        pair_partials = shared.build_partials;
        q.list_cell = list_cell;
        ++q.list_builds;
      }
      gather.sheared = drift.sheared;
      pairs.cell = q.after;
      pairs.cell.take_rates_of(q.mid);
      gather.mid = q.mid;
      const int pair_chunks = chunk_count(list.size);
      for (int c = first_chunk(pair_chunks, rank, size); c < first_chunk(pair_chunks, rank + 1, size); ++c) pairs(c);
      sync();
      for (int c = d0; c < d1; ++c) gather(c);
      sync();
      // The totals in chunk order, and the uniform drift local damping leaves (DemCore::step_together).
      q.totals = totals_of_partials(pair_partials, pair_chunks, shared.particle_partials);
      if (shared.local_damping > 0.0 && q.totals.mass > 0.0) {
        removal.ux = q.totals.momentum[0] / q.totals.mass;
        removal.uy = q.totals.momentum[1] / q.totals.mass;
        for (int c = d0; c < d1; ++c) removal(c);
      }
      // Simulation::end_step: the stress, its response to the step's rates, the cell's second
      // half-kick, the clock; a non-finite step goes back to the host's watchdog.
      stress_of_virial(q.totals.virial, q.cell, q.stress);
      q.response = response_at(q.totals.viscous, q.mid);
      cell_half_kick(q.control, q.cell, q.stress, q.response, q.dt);
      ++q.step;
      q.time += q.dt;
      ++q.steps_done;
      if (!step_is_finite(q.totals, q.cell, q.stress)) {
        q.stop = TeamStop::kNonFinite;
        break;
      }
    }
    if (rank == 0) {
      shared.request = q;
      shared.built = built;
      shared.built_pairs = list.size;
    }
  }
};

}  // namespace

// The launch of the samples of one contact law.
template <class Law>
struct TeamLaunch {
  static void run(const Law& law, const std::vector<TeamRequest*>& group) {
    const int count = int(group.size());
    Kokkos::View<TeamSample<Law>*, MemSpace> samples("cohdem::team_samples", count);
    auto host = Kokkos::create_mirror_view(samples);
    for (int b = 0; b < count; ++b) {
      TeamRequest& q = *group[b];
      DemCore& c = *q.core;
      c.ensure_partials();
      TeamSample<Law>& s = host(b);
      const PeriodicCell start = periodic_cell_of(q.cell);  // replaced at each step
      s.drift = kick_and_drift_kernel(c.particles_, q.dt, start, start, c.neighbors_.reference_position(),
                                      c.local_damping_, c.particle_partials_);
      const PairJob job{&c.particles_, &c.contacts_, start, q.dt, c.pair_partials_};
      s.pairs = pair_force_kernel(law, job, pair_lanes_for(job, c.pair_loop_));
      s.gather = gather_and_kick_kernel(c.particles_, c.contacts_, q.dt, start, c.local_damping_, c.particle_partials_);
      s.removal = remove_velocity_kernel(c.particles_, 0.0, 0.0);
      s.pair_partials = c.pair_partials_;
      s.particle_partials = c.particle_partials_;
      s.disk_chunks = chunk_count(c.particles_.size());
      s.list = list_arrays(c.contacts_);
      s.list_cell = c.neighbors_.reference_cell();
      s.skin = c.neighbors_.settings().skin;
      s.local_damping = c.local_damping_;
      s.build.cutoff = c.neighbors_.cutoff();
      s.builds = c.team_builds_;
      if (s.builds) prepare_builds(law, q.dt, start, c, s);
      s.request = q;
      s.request.steps_done = 0;
      s.request.stop = TeamStop::kSteps;
    }
    Kokkos::deep_copy(samples, host);
    const TeamSizing sizing = team_sizing_for(count);
    const auto start = std::chrono::steady_clock::now();
    Kokkos::parallel_for("cohdem::team_steps", TeamPolicy(count, sizing.size), TeamStepKernel<Law>{samples});
    Kokkos::fence();
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    Kokkos::deep_copy(host, samples);
    double disk_steps = 0.0;
    for (int b = 0; b < count; ++b) disk_steps += double(host(b).request.steps_done) * group[b]->core->particles_.size();
    record_launch(sizing, took.count(), disk_steps);
    for (int b = 0; b < count; ++b) {
      DemCore* core = group[b]->core;
      *group[b] = host(b).request;
      group[b]->core = core;
      if (host(b).built >= 0) core->adopt_team_list(host(b).built, host(b).built_pairs, group[b]->list_cell);
    }
  }

  // The team's builds of sample `c`: its TeamLists with room to spare, and the step kernels of
  // each of their lists.
  static void prepare_builds(const Law& law, double dt, const PeriodicCell& start, DemCore& c, TeamSample<Law>& s) {
    TeamLists& lists = c.team_lists_;
    lists.ensure(c.particles_.size(), c.contacts_.size(), c.team_list_headroom_);
    TeamBuild<Law>& b = s.build;
    b.s = c.particles_.reduced_position();
    b.s_ref = c.neighbors_.reference_position();
    b.d = c.particles_.diameter();
    b.scratch = lists.scratch;
    b.n = c.particles_.size();
    b.capacity = lists.capacity();
    b.bin_capacity = lists.bin_capacity();
    b.reach = c.neighbors_.reach();
    s.build_partials = lists.pair_partials;
    for (int k = 0; k < 2; ++k) {
      Contacts& list = lists.list(k);
      b.lists[k] = list_arrays(list);
      b.constants[k] = pair_constants_kernel(law, c.particles_, list);
      const PairJob job{&c.particles_, &list, start, dt, lists.pair_partials};
      s.pairs_on[k] = pair_force_kernel(law, job, pair_lanes_for(job, c.pair_loop_));
      s.gather_on[k] = gather_and_kick_kernel(c.particles_, list, dt, start, c.local_damping_, c.particle_partials_);
    }
  }
};

StepRequest finishing_step(const TeamRequest& q) {
  StepRequest r;
  r.core = q.core;
  r.dt = q.dt;
  r.mid = q.mid;
  r.after = q.after;
  r.drifted = true;
  r.max_displacement = q.max_displacement;
  return r;
}

void DemCore::step_in_teams(std::vector<TeamRequest>& requests) {
  // One launch per contact law among the samples.
  std::vector<bool> launched(requests.size(), false);
  for (size_t first = 0; first < requests.size(); ++first) {
    if (launched[first]) continue;
    const ContactParams& lead = requests[first].core->params_;
    std::vector<TeamRequest*> group;
    for (size_t k = first; k < requests.size(); ++k) {
      if (launched[k] || requests[k].core->params_ != lead) continue;
      launched[k] = true;
      group.push_back(&requests[k]);
    }
    with_contact_law(lead, [&](auto law) { TeamLaunch<decltype(law)>::run(law, group); });
  }
}

}  // namespace cohdem
