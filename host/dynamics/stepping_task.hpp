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
  virtual void after_step() = 0;      // the task's own work after each step

 protected:
  Simulation& simulation_;
};

// A fixed number of steps.
class StepCount : public SteppingTask {
 public:
  StepCount(Simulation& simulation, long long steps) : SteppingTask(simulation), left_(steps) {}
  bool finished() const override { return left_ <= 0; }
  void after_step() override { --left_; }

 private:
  long long left_;
};

}  // namespace cohdem
