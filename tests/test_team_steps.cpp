// The team path (kernels/team_steps.hpp): a sample stepped many steps per launch, a team of
// threads per sample, ends in the states the device-wide path gives it, bit for bit, alone or
// with 2 or 16 other samples in the launch; registered for 1 and 2 threads (team sizes 1 and 2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "host/dynamics/lockstep.hpp"
#include "host/state/finite_watchdog.hpp"
#include "host_setup.hpp"
#include "state_difference.hpp"

namespace cohdem::test {
namespace {

// A sample of each contact law: with and without adhesion and rolling resistance, local damping
// with its gate, and 300 disks (three chunks: both threads of a team share each phase).
std::string scene_text(int law, int n, int seed) {
  const char* const material[] = {"[material]\nF0 = 0.0\n", "", "[material]\nmu_R = 0.01\n",
                                  "[material]\nF0 = 0.0\nmu_R = 0.01\n"};
  const char* const program[] = {"P_over_KN = 1e-4\n", "P_star = 0.1\n", "P_star = 1\n", "P_over_KN = 1e-3\n"};
  std::string text = material[law % 4];
  text += "[sample]\nN = " + std::to_string(n) + "\nphi = 0.35\nseed = " + std::to_string(seed) + "\n";
  text += std::string("[program]\n") + program[law % 4] + "max_time = 6\n";
  // Local damping with its gate (law 1), and from the start (law 3: the velocity removal runs).
  if (law % 2 == 1)
    text += "[numerics]\nlocal_damping = 0.3\nlocal_damping_settle_time = " + std::string(law % 4 == 1 ? "1" : "0") + "\n";
  return text;
}

struct Outcome {
  SystemState state;
  RelaxResult result;
  long long team_steps = 0, team_rebuilds = 0;
  std::vector<TimeSeriesRow> rows;
};

// A few plain steps, then a relaxation under stress control, on the path asked for.
Outcome run_sample(const Scene& scene, SteppingPath path, Lockstep* lockstep = nullptr) {
  Simulation sim = stress_controlled(scene);
  sim.set_stepping_path(path);
  sim.set_lockstep(lockstep);
  Outcome o;
  o.result = steps_then_relaxation(sim, scene);
  o.state = sim.snapshot();
  o.team_steps = sim.team_steps();
  o.team_rebuilds = sim.team_rebuilds();
  o.rows = sim.take_timeseries();
  return o;
}

void expect_same(const Outcome& a, const Outcome& b, const std::string& what) {
  EXPECT_EQ(difference(a.state, b.state), "") << what;
  EXPECT_EQ(a.result.equilibrated, b.result.equilibrated) << what;
  EXPECT_TRUE(same_bits(a.result.last_check.max_force, b.result.last_check.max_force)) << what;
  EXPECT_TRUE(same_bits(a.result.simulated_time, b.result.simulated_time)) << what;
  ASSERT_EQ(a.rows.size(), b.rows.size()) << what;
  for (size_t k = 0; k < a.rows.size(); ++k)
    EXPECT_TRUE(same_bits(a.rows[k], b.rows[k])) << what << ", time-series row " << k;
}

TEST(TeamSteps, ALoneSampleEndsAsOnTheDeviceWidePath) {
  for (int law = 0; law < 4; ++law) {
    const Scene scene = scene_of(scene_text(law, law == 1 ? 300 : 120, 3 + law));
    const Outcome wide = run_sample(scene, SteppingPath::kDeviceWide);
    const Outcome team = run_sample(scene, SteppingPath::kTeam);
    expect_same(wide, team, "law " + std::to_string(law));
    // Each path really ran: the team path took every step (the first forces built the list) and
    // handed back its rebuilds; the samples compacted from phi = 0.35.
    EXPECT_EQ(wide.team_steps, 0);
    EXPECT_EQ(team.team_steps, team.state.step) << "law " << law;
    EXPECT_GT(team.team_rebuilds, 0) << "law " << law;
    EXPECT_GT(team.state.step, 200) << "law " << law;
  }
}

TEST(TeamSteps, SamplesOfOneLaunchEndAsAlone) {
  for (const int samples : {3, 17}) {
    std::vector<Scene> scenes;
    for (int k = 0; k < samples; ++k) scenes.push_back(scene_of(scene_text(k, 60 + 20 * (k % 5), 11 + k)));
    std::vector<Outcome> alone;
    for (const Scene& s : scenes) alone.push_back(run_sample(s, SteppingPath::kDeviceWide));
    Lockstep lockstep;
    std::vector<Outcome> together(scenes.size());
    std::vector<std::function<void()>> jobs;
    for (size_t k = 0; k < scenes.size(); ++k)
      jobs.push_back([&, k] { together[k] = run_sample(scenes[k], SteppingPath::kTeam, &lockstep); });
    lockstep.run(jobs);
    for (size_t k = 0; k < scenes.size(); ++k) {
      expect_same(alone[k], together[k], "sample " + std::to_string(k) + " of " + std::to_string(samples));
      EXPECT_GT(together[k].team_steps, 0);
    }
    // Many steps per round: far fewer rounds of launches than the samples' steps.
    EXPECT_LT(10 * lockstep.batched_steps(), lockstep.sample_steps());
  }
}

// A step gone non-finite (here a NaN cell mass) stops the team where the device-wide path stops,
// with the same message.
TEST(TeamSteps, ANonFiniteStepIsNamedAsOnTheDeviceWidePath) {
  const Scene scene = scene_of(scene_text(1, 120, 5));
  std::string message[2];
  long long step[2];
  for (const SteppingPath path : {SteppingPath::kDeviceWide, SteppingPath::kTeam}) {
    Simulation sim = stress_controlled(scene);
    sim.set_stepping_path(path);
    sim.advance(20);
    CellControlSettings broken = stress_control_for(scene, scene.program.pressure, sim.snapshot().particles);
    broken.mass = std::nan("");
    sim.set_cell_control(broken);
    const int k = path == SteppingPath::kTeam;
    try {
      sim.advance(30);
      ADD_FAILURE() << "no NumericalFailure";
    } catch (const NumericalFailure& e) {
      message[k] = e.what();
    }
    step[k] = sim.step_count();
    if (path == SteppingPath::kTeam) {
      EXPECT_GT(sim.team_steps(), 0);
    }
  }
  EXPECT_EQ(message[0], message[1]);
  EXPECT_NE(message[0].find("numerical failure at step 21"), std::string::npos) << message[0];
  EXPECT_EQ(step[0], step[1]);
}

}  // namespace
}  // namespace cohdem::test
