#pragma once
// A run of time steps of one Simulation that decides after each step whether it goes on: what a
// Lockstep (lockstep.hpp) interleaves with the runs of other samples. Simulation::relax and
// Simulation::advance are the two.
namespace cohdem {

class Simulation;

class SteppingTask {
 public:
  explicit SteppingTask(Simulation& simulation) : simulation_(simulation) {}
  virtual ~SteppingTask() = default;
  Simulation& simulation() { return simulation_; }

  virtual bool finished() const = 0;  // before the first step too: a task may take none
  // Steps that may run before the task's own work is next due (>= 1 while not finished): the
  // team path (kernels/team_steps.hpp) takes up to that many in one launch.
  virtual long long steps_ahead() const = 0;
  // The task's own work after `steps` steps (at most steps_ahead()).
  virtual void after_steps(long long steps) = 0;

 protected:
  Simulation& simulation_;
};

// A fixed number of steps.
class StepCount : public SteppingTask {
 public:
  StepCount(Simulation& simulation, long long steps) : SteppingTask(simulation), left_(steps) {}
  bool finished() const override { return left_ <= 0; }
  long long steps_ahead() const override { return left_; }
  void after_steps(long long steps) override { left_ -= steps; }

 private:
  long long left_;
};

}  // namespace cohdem
