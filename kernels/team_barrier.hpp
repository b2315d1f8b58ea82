#pragma once
// The barrier and the division of work among the threads of a team of the team path
// (team_steps.hpp), shared by its steps and its neighbor builds (team_rebuild.hpp).
#include <thread>

#include "kokkos_types.hpp"

namespace cohdem {

using TeamPolicy = Kokkos::TeamPolicy<ExecSpace>;
using TeamMember = TeamPolicy::member_type;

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

// A team member's hold on its team's barrier: sync() waits for the whole team.
struct TeamSync {
  const TeamMember& team;
  TeamBarrier& barrier;
  int sense = 0;
  KOKKOS_INLINE_FUNCTION TeamSync(const TeamMember& team_, TeamBarrier& barrier_) : team(team_), barrier(barrier_) {}
  KOKKOS_INLINE_FUNCTION void operator()() { team_sync(team, barrier, sense); }
  KOKKOS_INLINE_FUNCTION int rank() const { return team.team_rank(); }
  KOKKOS_INLINE_FUNCTION int size() const { return team.team_size(); }
};

// The chunks [first_chunk(n, r), first_chunk(n, r + 1)) of n are team member r's: contiguous, so
// that the members share as few cache lines of the disks' rows and of the partials as can be.
KOKKOS_INLINE_FUNCTION int first_chunk(int chunks, int rank, int size) { return int((long long)chunks * rank / size); }

}  // namespace cohdem
