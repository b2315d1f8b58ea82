// The team path (kernels/team_steps.hpp): a sample stepped many steps per launch, a team of
// threads per sample, ends in the states the device-wide path gives it, bit for bit, alone or
// with 2 or 16 other samples in the launch; registered for 1 and 2 threads (team sizes 1 and 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "host/dynamics/lockstep.hpp"
#include "host/state/finite_watchdog.hpp"
#include "kernels/team_size_choice.hpp"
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
  long long team_steps = 0, team_builds = 0, team_rebuilds = 0;
  std::vector<TimeSeriesRow> rows;
};

// Where the team path builds its neighbor lists: in the team with room to spare (the default),
// in the team with no room beyond the last list's pairs (a list that grows is handed back), or
// never (every rebuild handed back).
enum class Builds { kInTeam, kNoRoom, kHandedBack };

// A few plain steps, then a relaxation under stress control, on the path asked for.
Outcome run_sample(const Scene& scene, SteppingPath path, Lockstep* lockstep = nullptr,
                   Builds builds = Builds::kInTeam) {
  Simulation sim = stress_controlled(scene);
  sim.set_stepping_path(path);
  sim.set_lockstep(lockstep);
  if (builds == Builds::kNoRoom) sim.set_team_builds(true, 1.0);
  if (builds == Builds::kHandedBack) sim.set_team_builds(false);
  Outcome o;
  o.result = steps_then_relaxation(sim, scene);
  o.state = sim.snapshot();
  o.team_steps = sim.team_steps();
  o.team_builds = sim.team_builds();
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

// A team of every thread for a lone sample (2 in the test's 2-thread run), not the size the
// launches' timing would choose; restored to the choice by measurement at the end of the scope.
struct TeamOfAllThreads {
  TeamOfAllThreads() { fix_team_size(ExecSpace().concurrency()); }
  ~TeamOfAllThreads() { fix_team_size(0); }
};

TEST(TeamSteps, ALoneSampleEndsAsOnTheDeviceWidePath) {
  const TeamOfAllThreads all_threads;
  long long builds = 0, handed_back_for_room = 0;
  for (int law = 0; law < 4; ++law) {
    const Scene scene = scene_of(scene_text(law, law == 1 ? 300 : 120, 3 + law));
    const Outcome wide = run_sample(scene, SteppingPath::kDeviceWide);
    const std::string what = "law " + std::to_string(law);
    // Each path really ran: the team path took every step (the first forces built the list) and
    // rebuilt its lists where it was asked to; the samples compacted from phi = 0.35.
    EXPECT_EQ(wide.team_steps, 0);
    EXPECT_GT(wide.state.step, 200) << what;
    const Outcome team = run_sample(scene, SteppingPath::kTeam);
    expect_same(wide, team, what + ", lists built in the team");
    EXPECT_EQ(team.team_steps, team.state.step) << what;
    // Most lists built in the team: one that grew by more than the room kept goes to the host.
    const long long rebuilds = team.team_builds + team.team_rebuilds;
    EXPECT_GT(team.team_builds, team.team_rebuilds) << what;
    const Outcome handed_back = run_sample(scene, SteppingPath::kTeam, nullptr, Builds::kHandedBack);
    expect_same(wide, handed_back, what + ", lists built by the host");
    EXPECT_EQ(handed_back.team_builds, 0) << what;
    EXPECT_EQ(handed_back.team_rebuilds, rebuilds) << what;
    const Outcome no_room = run_sample(scene, SteppingPath::kTeam, nullptr, Builds::kNoRoom);
    expect_same(wide, no_room, what + ", lists built in the team without room to spare");
    EXPECT_EQ(no_room.team_builds + no_room.team_rebuilds, rebuilds) << what;
    builds += team.team_builds;
    handed_back_for_room += team.team_rebuilds;
  }
  // Both ways of a rebuild ran with the default room: these compacting samples' lists grow by
  // more than a quarter between some of their builds.
  EXPECT_GT(builds, 0);
  EXPECT_GT(handed_back_for_room, 0);
}

// The team size chosen by the launches' timing (sizes 1 and 2 in turn in the 2-thread run) moves
// no bit either.
TEST(TeamSteps, ATeamSizeChosenByTimingChangesNoResult) {
  const Scene scene = scene_of(scene_text(1, 300, 4));
  const Outcome wide = run_sample(scene, SteppingPath::kDeviceWide);
  fix_team_size(0);
  expect_same(wide, run_sample(scene, SteppingPath::kTeam), "team size chosen by timing");
}

// The choice tries every size first, then takes the cheapest, tries the others again once per
// cycle of 32 launches, and follows a change of the machine within a cycle or two.
TEST(TeamSteps, TheTeamSizeChoiceTakesTheCheapestAndFollowsAChange) {
  TeamSizeChoice choice(4);
  ASSERT_EQ(choice.candidates(), 3);  // 1, 2, 4
  double cost[5] = {0, 1.0, 0.6, 0.0, 0.8};  // seconds per disk-step of each size
  std::vector<int> sizes;
  const auto launch = [&](int n) {
    for (int k = 0; k < n; ++k) {
      const int size = choice.next();
      sizes.push_back(size);
      choice.record(size, cost[size]);
    }
  };
  launch(3);
  EXPECT_EQ(sizes, (std::vector<int>{1, 2, 4}));
  sizes.clear();
  launch(64);
  const auto count = [&](int size) { return std::count(sizes.begin(), sizes.end(), size); };
  EXPECT_EQ(count(2), 64 - 4);  // the cheapest, but for one try of each other size per cycle
  EXPECT_EQ(count(1), 2);
  EXPECT_EQ(count(4), 2);
  // Size 2 becomes the dearest: a cycle later size 4 runs the most.
  cost[2] = 2.0;
  sizes.clear();
  launch(64);
  EXPECT_GT(count(4), 50);
  EXPECT_LT(count(2), 8);
  // One size only: no choice.
  TeamSizeChoice one(1);
  EXPECT_EQ(one.candidates(), 1);
  for (int k = 0; k < 40; ++k) {
    EXPECT_EQ(one.next(), 1);
    one.record(1, 1.0);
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
