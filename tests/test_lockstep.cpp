// Batched samples (host/dynamics/lockstep.hpp, DemCore::step_together): samples stepped together
// end in states bitwise equal to their runs alone, whatever the batch and the thread count.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "host/dynamics/lockstep.hpp"
#include "host_setup.hpp"
#include "state_difference.hpp"

namespace cohdem::test {
namespace {

// Scenes of different laws, sizes and aids: their pair kernels launch in two groups, their kicks
// with and without local damping.
const char* const kScenes[] = {
    R"([material]
F0 = 0.0
[sample]
N = 120
phi = 0.4
seed = 3
[program]
P_over_KN = 1e-4
max_time = 12
)",
    R"([sample]
N = 100
phi = 0.3
seed = 5
[program]
P_star = 0.1
max_time = 10
[numerics]
local_damping = 0.3
local_damping_settle_time = 2
)",
    R"([sample]
N = 90
phi = 0.3
seed = 8
[program]
P_star = 0.1
max_time = 6
)"};

struct Outcome {
  SystemState state;
  RelaxResult result;
};

// A few plain steps, then a relaxation (stress control at the scene's pressure).
Outcome run_sample(const Scene& scene, Lockstep* lockstep) {
  Simulation sim = stress_controlled(scene);
  sim.set_lockstep(lockstep);
  Outcome o;
  o.result = steps_then_relaxation(sim, scene);
  o.state = sim.snapshot();
  return o;
}

TEST(Lockstep, SamplesSteppedTogetherEndAsAlone) {
  std::vector<Scene> scenes;
  for (const char* text : kScenes) scenes.push_back(scene_of(text));
  std::vector<Outcome> alone;
  for (const Scene& s : scenes) alone.push_back(run_sample(s, nullptr));

  // The batch of all three, and a batch of the same sample twice beside another.
  for (const std::vector<int>& batch : {std::vector<int>{0, 1, 2}, std::vector<int>{2, 1, 2}}) {
    Lockstep lockstep;
    std::vector<Outcome> together(batch.size());
    std::vector<std::function<void()>> jobs;
    for (size_t k = 0; k < batch.size(); ++k)
      jobs.push_back([&, k] { together[k] = run_sample(scenes[batch[k]], &lockstep); });
    lockstep.run(jobs);
    for (size_t k = 0; k < batch.size(); ++k) {
      const Outcome& a = alone[batch[k]];
      const Outcome& b = together[k];
      EXPECT_EQ(difference(a.state, b.state), "") << "sample " << batch[k] << " at place " << k;
      EXPECT_EQ(a.result.equilibrated, b.result.equilibrated);
      EXPECT_TRUE(same_bits(a.result.last_check.max_force, b.result.last_check.max_force));
      EXPECT_TRUE(same_bits(a.result.simulated_time, b.result.simulated_time));
    }
    // The samples took different numbers of steps: the batch shrank as they finished.
    EXPECT_GT(lockstep.batched_steps(), 0);
    EXPECT_LT(lockstep.batched_steps(), lockstep.sample_steps());
  }
  // The samples really moved, and not all alike.
  EXPECT_NE(difference(alone[0].state, alone[1].state), "");
  EXPECT_GT(alone[1].state.step, 37);
}

TEST(Lockstep, AFailingJobLeavesTheOthersAsAloneAndIsRethrown) {
  const Scene scene = scene_of(kScenes[2]);
  const Outcome alone = run_sample(scene, nullptr);
  Lockstep lockstep;
  Outcome together;
  const std::vector<std::function<void()>> jobs = {[&] {
                                                     Simulation sim = stress_controlled(scene);
                                                     sim.set_lockstep(&lockstep);
                                                     sim.advance(5);
                                                     throw std::runtime_error("sample 0 gives up");
                                                   },
                                                   [&] { together = run_sample(scene, &lockstep); }};
  try {
    lockstep.run(jobs);
    FAIL() << "the failure of job 0 was not rethrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "sample 0 gives up");
  }
  EXPECT_EQ(difference(alone.state, together.state), "");
}

TEST(Lockstep, TaskOutsideItsJobsIsALogicError) {
  const Scene scene = scene_of(kScenes[2]);
  Lockstep lockstep;
  Simulation sim = stress_controlled(scene);
  sim.set_lockstep(&lockstep);
  EXPECT_THROW(sim.advance(3), std::logic_error);
}

}  // namespace
}  // namespace cohdem::test
