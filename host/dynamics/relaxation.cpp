#include "host/dynamics/relaxation.hpp"

#include <algorithm>
#include <cmath>

#include "host/dynamics/remaining_time.hpp"

namespace cohdem {

Relaxation::Relaxation(Simulation& simulation, const EquilibriumCriterion& criterion, double max_time, int check_every,
                       const std::function<void(const Progress&)>& on_progress, double progress_seconds,
                       double max_strain)
    : SteppingTask(simulation),
      criterion_(criterion),
      on_progress_(on_progress),
      check_every_(check_every),
      progress_seconds_(progress_seconds),
      max_strain_(max_strain),
      l1_(simulation.cell().length[0]),
      l2_(simulation.cell().length[1]),
      tilt_(simulation.unwrapped_tilt()),
      max_steps_((long long)std::ceil(max_time / simulation.dt())),
      t_start_(simulation.time()),
      start_(Clock::now()),
      last_report_(start_) {}

long long Relaxation::steps_ahead() const {
  return std::min(max_steps_ - done_, check_every_ - simulation_.step_ % check_every_);
}

void Relaxation::after_steps(long long steps) {
  Simulation& sim = simulation_;
  const long long first = done_;
  done_ += steps;
  const long long k = done_ - 1;  // the last step's index
  if (sim.step_ % check_every_ == 0) {
    sim.core_.set_local_damping(sim.gate_.update(sim.time_, sim.totals_.touching, sim.totals_.interacting));
    result_.last_check = sim.check(criterion_);
    if (result_.last_check.converged()) {
      result_.equilibrated = true;
      return;
    }
    if (max_strain_ < HUGE_VAL) {
      result_.strain = strain_since(l1_, l2_, tilt_, sim);
      if (result_.strain > max_strain_) {
        result_.strain_exceeded = true;
        return;
      }
    }
  }
  const long long every = 256;  // steps between looks at the clock
  if (on_progress_ && (first + every - 1) / every * every <= k) {
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_report_).count() >= progress_seconds_) {
      last_report_ = now;
      const double wall = std::chrono::duration<double>(now - start_).count();
      // At most: the budget's steps left, at the pace of those done.
      const double remaining = remaining_seconds(wall, double(k + 1), double(max_steps_ - k - 1));
      const EquilibriumCheck c = sim.check(criterion_);
      on_progress_({sim.time_, 0.5 * (sim.stress_[0][0] + sim.stress_[1][1]), sim.solid_fraction(), c.kinetic_per_grain,
                    c.max_force, wall, remaining});
    }
  }
}

RelaxResult Relaxation::result() {
  Simulation& sim = simulation_;
  if (!result_.equilibrated) result_.last_check = sim.check(criterion_);
  result_.strain = strain_since(l1_, l2_, tilt_, sim);
  result_.simulated_time = sim.time_ - t_start_;
  result_.wall_seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  return result_;
}

}  // namespace cohdem
