#include "team_steps.hpp"

#include <algorithm>
#include <thread>

#include "dem_core.hpp"
#include "features.hpp"
#include "integrator_kernels.hpp"
#include "pair_lanes.hpp"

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

int team_size_for(int samples) {
#if defined(KOKKOS_ENABLE_CUDA)
  (void)samples;
  return 128;  // chunks of 8 disks: 1400 disks and their pairs give each thread a few chunks
#else
  // Every thread busy: one team of them all for a lone sample, else a thread per sample.
  const int threads = std::max(1, ExecSpace().concurrency());
  return std::max(1, threads / std::max(1, std::min(samples, threads)));
#endif
}

namespace {

using TeamPolicy = Kokkos::TeamPolicy<ExecSpace>;
using TeamMember = TeamPolicy::member_type;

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
// A team's barrier. On a GPU, the block's. On CPU threads, a spin on one cache line: Kokkos's
// host barrier backs off into sched_yield, a system call that cost a lone sample's 2-thread team
// a third of its time on a virtual machine; this one yields only after about a millisecond of
// spinning (an oversubscribed machine, where spinning would starve the thread it waits for).
struct alignas(64) TeamBarrier {
  int arrived = 0;
  int sense = 0;
};

KOKKOS_INLINE_FUNCTION void team_sync(const TeamMember& team, TeamBarrier& barrier, int& sense) {
#if defined(KOKKOS_ENABLE_CUDA)
  (void)barrier;
  (void)sense;
  team.team_barrier();
#else
  if (team.team_size() == 1) return;
  sense ^= 1;
  if (__atomic_add_fetch(&barrier.arrived, 1, __ATOMIC_ACQ_REL) == team.team_size()) {
    __atomic_store_n(&barrier.arrived, 0, __ATOMIC_RELAXED);
    __atomic_store_n(&barrier.sense, sense, __ATOMIC_RELEASE);
    return;
  }
  for (long spins = 0; __atomic_load_n(&barrier.sense, __ATOMIC_ACQUIRE) != sense; ++spins) {
    if (spins > (1L << 17)) {
      std::this_thread::yield();
    } else {
#if defined(__x86_64__)
      __builtin_ia32_pause();
#endif
    }
  }
#endif
}

template <class Law>
struct TeamSample {
  TeamBarrier barrier;
  KickAndDriftKernel drift;
  PairForceKernel<Law> pairs;
  GatherAndKickKernel gather;
  RemoveVelocityKernel removal;
  PartialsView pair_partials, particle_partials;
  int disk_chunks = 0, pair_chunks = 0;
  bool has_pairs = false;
  PeriodicCell list_cell;  // the cell of the last neighbor build
  double cutoff = 0.0, skin = 0.0, local_damping = 0.0;
  TeamRequest request;
};

// The chunks [first_chunk(n, r), first_chunk(n, r + 1)) of n are team member r's: contiguous, so
// that the members share as few cache lines of the disks' rows and of the partials as can be.
KOKKOS_INLINE_FUNCTION int first_chunk(int chunks, int rank, int size) { return int((long long)chunks * rank / size); }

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
    const int rank = team.team_rank(), size = team.team_size();
    int sense = 0;
    for (int k = 0; k < q.max_steps; ++k) {
      // Simulation::begin_step: the cell's first half-kick and its mid- and end-of-step shapes.
      cell_begin_step(q.control, q.cell, q.stress, q.response, q.dt, q.mid, q.after);
      drift.mid = q.mid;
      drift.after = q.after;
      drift.sheared = gather.sheared = q.mid.tilt != 0.0 || q.mid.shear_rate != 0.0;
      for (int c = first_chunk(shared.disk_chunks, rank, size); c < first_chunk(shared.disk_chunks, rank + 1, size);
           ++c)
        drift(c);
      team_sync(team, shared.barrier, sense);
      // DemCore::forces_and_kick: the rebuild test, then the pair forces at the end of the step.
      q.max_displacement = dm::sqrt(combined_column(shared.particle_partials, kMaxDisplacement2, true));
      if (rebuild_needed(q.max_displacement, q.after, shared.list_cell, shared.cutoff, shared.skin)) {
        q.stop = TeamStop::kRebuild;
        break;
      }
      pairs.cell = q.after;
      pairs.cell.take_rates_of(q.mid);
      gather.mid = q.mid;
      for (int c = first_chunk(shared.pair_chunks, rank, size); c < first_chunk(shared.pair_chunks, rank + 1, size);
           ++c)
        pairs(c);
      team_sync(team, shared.barrier, sense);
      for (int c = first_chunk(shared.disk_chunks, rank, size); c < first_chunk(shared.disk_chunks, rank + 1, size);
           ++c)
        gather(c);
      team_sync(team, shared.barrier, sense);
      // The totals in chunk order, and the uniform drift local damping leaves (DemCore::step_together).
      q.totals = totals_of_partials(shared.pair_partials, shared.has_pairs, shared.particle_partials);
      if (shared.local_damping > 0.0 && q.totals.mass > 0.0) {
        removal.ux = q.totals.momentum[0] / q.totals.mass;
        removal.uy = q.totals.momentum[1] / q.totals.mass;
        for (int c = first_chunk(shared.disk_chunks, rank, size); c < first_chunk(shared.disk_chunks, rank + 1, size);
             ++c)
          removal(c);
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
    if (rank == 0) shared.request = q;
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
      s.pair_chunks = chunk_count(c.contacts_.size());
      s.has_pairs = c.contacts_.size() > 0;
      s.list_cell = c.neighbors_.reference_cell();
      s.cutoff = c.neighbors_.cutoff();
      s.skin = c.neighbors_.settings().skin;
      s.local_damping = c.local_damping_;
      s.request = q;
      s.request.steps_done = 0;
      s.request.stop = TeamStop::kSteps;
    }
    Kokkos::deep_copy(samples, host);
    Kokkos::parallel_for("cohdem::team_steps", TeamPolicy(count, team_size_for(count)), TeamStepKernel<Law>{samples});
    Kokkos::deep_copy(host, samples);
    for (int b = 0; b < count; ++b) {
      DemCore* core = group[b]->core;
      *group[b] = host(b).request;
      group[b]->core = core;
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
