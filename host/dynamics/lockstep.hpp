#pragma once
// Several samples stepped together (batched samples). Each sample's work (its whole run:
// preparation, stages, output) is a job written as if it ran alone, run as a coroutine on the
// thread that called run(): the jobs take turns, so they share no state and need no locks. When
// a job calls Simulation::relax or Simulation::advance, its task waits and the next job runs;
// once every job waits or has ended, all waiting tasks are stepped together
// (DemCore::step_together: one launch per kernel for all of them) and a job resumes only when its
// task ends. A sample's states are bitwise those of its run alone (tests/test_lockstep.cpp): the
// batch changes only which launch carries its chunks.
//
// Coroutines (ucontext), not threads: Kokkos launches only from the thread it was initialized on,
// and a job launches kernels of its own (the first forces of a stage, state copies).
#include <ucontext.h>

#include <exception>
#include <functional>
#include <memory>
#include <vector>

#include "host/dynamics/stepping_task.hpp"

namespace cohdem {

class Lockstep {
 public:
  Lockstep() = default;
  Lockstep(const Lockstep&) = delete;
  Lockstep& operator=(const Lockstep&) = delete;
  ~Lockstep();

  // Runs every job to its end. The first exception of a job, in job order, is rethrown once all
  // have ended; the others still run to their end.
  void run(const std::vector<std::function<void()>>& jobs);

  // From a job of run(): steps `task` with the tasks of the other jobs until it is finished.
  // Rethrows what stepping it threw (a numerical failure of this sample).
  void step_until_finished(SteppingTask& task);

  // Rounds of launches so far (each carries one step of each device-wide sample, and several
  // of each team-path sample), and the samples' steps they carried.
  long long batched_steps() const { return batched_steps_; }
  long long sample_steps() const { return sample_steps_; }
  // Wall seconds of run() so far, and of them those in the rounds' launches: the rest is the
  // samples' own work between rounds (their first forces, state writes, moduli, analysis), which
  // the others wait for.
  double run_seconds() const { return run_seconds_; }
  double launch_seconds() const { return launch_seconds_; }

 private:
  static constexpr int kScheduler = -1;
  struct Member {
    const std::function<void()>* job = nullptr;
    ucontext_t context;
    void* stack = nullptr;
    SteppingTask* task = nullptr;  // waiting to be stepped
    std::exception_ptr job_error, task_error;
  };
  static void entry(unsigned high, unsigned low);  // a job's coroutine
  void resume(int member);                         // from the scheduler, until the job yields or ends
  void step_waiting_tasks();
  void release_stacks();

  ucontext_t scheduler_;
  int current_ = kScheduler;
  std::vector<std::unique_ptr<Member>> members_;
  long long batched_steps_ = 0, sample_steps_ = 0;
  double run_seconds_ = 0.0, launch_seconds_ = 0.0;
};

}  // namespace cohdem
