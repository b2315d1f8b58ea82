#pragma once
// Simulation::relax as a stepping task: the equilibrium checks and the progress reports after
// each step, until the criterion holds or the budget is spent.
#include <chrono>
#include <functional>

#include "host/dynamics/simulation.hpp"
#include "host/dynamics/stepping_task.hpp"

namespace cohdem {

class Relaxation : public SteppingTask {
 public:
  Relaxation(Simulation& simulation, const EquilibriumCriterion& criterion, double max_time, int check_every,
             const std::function<void(const Progress&)>& on_progress, double progress_seconds, double max_strain);

  bool finished() const override {
    return result_.equilibrated || result_.strain_exceeded || done_ >= max_steps_;
  }
  // Up to the next equilibrium check (every check_every steps of the global count), within the budget.
  long long steps_ahead() const override;
  void after_steps(long long steps) override;
  RelaxResult result();  // once finished: the last check, the simulated and wall time

 private:
  using Clock = std::chrono::steady_clock;
  const EquilibriumCriterion& criterion_;
  const std::function<void(const Progress&)>& on_progress_;
  int check_every_;
  double progress_seconds_, max_strain_;
  double l1_, l2_, tilt_;  // the cell at the start (strain_since)
  long long max_steps_, done_ = 0;
  double t_start_;
  Clock::time_point start_, last_report_;
  RelaxResult result_;
};

}  // namespace cohdem
