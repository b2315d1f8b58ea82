// Stress paths after the isotropic program (docs/SCENES.md, "[path]"): the stresses each plan
// imposes, the probe's directions from one start state, and short runs along a path and a probe:
// states at their imposed stresses, a failed state ending its direction, a resumed probe giving
// the states of the uninterrupted one.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "host/dynamics/cell_control.hpp"
#include "host/io/file_errors.hpp"
#include "host/io/lammps_data_file.hpp"
#include "host/io/run_file.hpp"
#include "host/protocol/loading_program.hpp"
#include "host/protocol/sample_run.hpp"
#include "host/protocol/stress_path.hpp"

namespace cohdem {
namespace {

using Control = CellControlSettings::Control;

// A cohesionless program to P = 1e-4 K_N = 10, then `path` (the [path] table's keys).
Scene scene_with_path(const std::string& path, const std::string& extra = "") {
  return parse_scene("[material]\nF0 = 0\ntangential_damping = 0.3\n[numerics]\ndt_fraction = 0.1\n"
                     "[sample]\nN = 100\nmc_sweeps = 10\n[program]\nP_over_KN = 1e-4\n[path]\n" +
                         path + extra + "[output]\nprogress_seconds = 1e9\n",
                     "path_test.toml");
}

std::vector<Stage> path_stages(const Scene& s) {
  std::vector<Stage> plan = sample_plan(s, SampleType::cohesionless);
  std::vector<Stage> out;
  for (const Stage& st : plan)
    if (st.on_path) out.push_back(st);
  return out;
}

double p_of(const CellControlSettings& c) { return 0.5 * (c.stress[kCell11] + c.stress[kCell22]); }
double q_of(const CellControlSettings& c) { return 0.5 * (c.stress[kCell22] - c.stress[kCell11]); }

TEST(PathPlan, BiaxialHoldsTheLateralStressAndRaisesTheAxialOne) {
  const Scene s = scene_with_path("type = \"biaxial\"\nstep = 0.1\nmax = 0.3\n");
  const double p0 = 10.0;
  const std::vector<Stage> path = path_stages(s);
  ASSERT_EQ(path.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const CellControlSettings& c = path[k].control;
    EXPECT_EQ(c.control[kCell11], Control::stress);
    EXPECT_EQ(c.control[kCell22], Control::stress);
    EXPECT_EQ(c.control[kCell12], Control::rate);  // the cell stays rectangular
    EXPECT_EQ(c.rate[kCell12], 0.0);
    EXPECT_NEAR(c.stress[kCell11], p0, 1e-12);
    EXPECT_NEAR(q_of(c), 0.1 * (k + 1) * p0, 1e-12);
    EXPECT_NEAR(path[k].pressure, p_of(c), 1e-12);  // the state stores its mean stress
    EXPECT_EQ(path[k].scale_pressure, p0);
    EXPECT_EQ(path[k].branch, Branch::path);
    EXPECT_EQ(branch_of_label(path[k].label), Branch::path) << path[k].label;
  }
}

TEST(PathPlan, ConstantPAndProportionalAndSimpleShear) {
  const double p0 = 10.0;
  for (const Stage& st : path_stages(scene_with_path("type = \"constant_p\"\nstep = 0.2\nmax = 0.4\n"))) {
    EXPECT_NEAR(p_of(st.control), p0, 1e-12);
    EXPECT_NEAR(q_of(st.control), st.x * p0, 1e-12);
  }
  const std::vector<Stage> prop = path_stages(scene_with_path("type = \"proportional\"\neta = 0.25\nstep = 0.5\nmax = 1\n"));
  ASSERT_EQ(prop.size(), 3u);  // x = 0 (the jump to q = eta p0), 0.5, 1
  for (const Stage& st : prop) {
    EXPECT_NEAR(p_of(st.control), p0 * (1 + st.x), 1e-12);
    EXPECT_NEAR(q_of(st.control) / p_of(st.control), 0.25, 1e-12);
  }
  EXPECT_EQ(prop[0].x, 0.0);
  for (const Stage& st : path_stages(scene_with_path("type = \"simple_shear\"\nstep = 0.1\nmax = 0.2\n"))) {
    const CellControlSettings& c = st.control;
    EXPECT_EQ(c.control[kCell11], Control::rate);  // no lateral strain
    EXPECT_EQ(c.rate[kCell11], 0.0);
    EXPECT_EQ(c.control[kCell22], Control::stress);
    EXPECT_EQ(c.control[kCell12], Control::stress);
    EXPECT_NEAR(c.stress[kCell22], p0, 1e-12);
    EXPECT_NEAR(c.stress[kCell12], st.x * p0, 1e-12);
  }
}

TEST(PathPlan, CyclesUnloadToTheStartAndReload) {
  const std::vector<Stage> path = path_stages(scene_with_path("type = \"constant_p\"\nstep = 0.1\nmax = 0.3\ncycles = [0.2]\n"));
  std::vector<std::pair<Branch, double>> got;
  for (const Stage& st : path) got.emplace_back(st.branch, std::round(st.x * 10));
  const std::vector<std::pair<Branch, double>> expected = {
      {Branch::path, 1},        {Branch::path, 2},        {Branch::path_unload, 1}, {Branch::path_unload, 0},
      {Branch::path_reload, 1}, {Branch::path_reload, 2}, {Branch::path, 3}};
  EXPECT_EQ(got, expected);
}

TEST(PathPlan, ProbeDirectionsEachStartFromTheConsolidatedState) {
  const Scene s = scene_with_path("type = \"probe\"\nstep = 0.5\nmax = 1\ndirections = [0, 90, 180]\n");
  const std::vector<Stage> plan = sample_plan(s, SampleType::cohesionless);
  const int start = 1;  // fluid, then the program's one state at P0
  ASSERT_EQ(plan.size(), 2u + 3u * 2u);
  const double p0 = 10.0;
  for (int d = 0; d < 3; ++d) {
    const Stage& first = plan[2 + 2 * d];
    const Stage& second = plan[3 + 2 * d];
    EXPECT_EQ(first.from, start);
    EXPECT_EQ(second.from, -1);
    EXPECT_EQ(first.path_end, 4 + 2 * d);
    EXPECT_EQ(second.path_end, 4 + 2 * d);
    const double theta = 90.0 * d * 3.14159265358979323846 / 180.0;
    EXPECT_NEAR(p_of(second.control), p0 * (1 + std::cos(theta)), 1e-12);
    EXPECT_NEAR(q_of(second.control), p0 * std::sin(theta), 1e-12);
    EXPECT_EQ(branch_of_label(first.label), Branch::probe) << first.label;
  }
}

TEST(PathPlan, OverconsolidationUnloadsIsotropicallyFirst) {
  const Scene s = parse_scene(
      "[material]\nF0 = 0\n[program]\nP_over_KN = 1e-5\nP_over_KN_max = 1e-4\nsteps_per_decade = 2\n"
      "[path]\ntype = \"constant_p\"\nOCR = 10\nstep = 0.5\nmax = 0.5\n",
      "ocr.toml");
  const std::vector<Stage> plan = sample_plan(s, SampleType::cohesionless);
  // fluid, 1e-5, 3.16e-5, 1e-4 (top), 3.16e-5, 1e-5 (p0 = top / 10), the path's one state
  ASSERT_EQ(plan.size(), 7u);
  EXPECT_EQ(plan[4].branch, Branch::decompression);
  EXPECT_NEAR(plan[5].pressure, 1.0, 1e-12);
  EXPECT_NEAR(plan[6].scale_pressure, 1.0, 1e-12);
}

TEST(PathPlan, PathsAtSeveralConsolidationPressuresLeaveTheCompressionToGoOn) {
  const Scene s = parse_scene(
      "[material]\nF0 = 0\n[program]\nP_over_KN = 1e-5\nP_over_KN_max = 1e-3\nsteps_per_decade = 1\n"
      "[path]\ntype = \"probe\"\nat = [1e-4, 1e-3]\nOCR = 2\nstep = 1\nmax = 1\ndirections = [0, 90]\n",
      "at.toml");
  const std::vector<Stage> plan = sample_plan(s, SampleType::cohesionless);
  std::vector<std::string> labels;
  for (const Stage& st : plan) labels.push_back(st.label);
  // At 1e-4: unloaded to 5e-5 (OCR 2), probed in two directions from there; the compression goes
  // on from the state at 1e-4 (stage 2); the same at the top.
  const std::vector<std::string> expected = {
      "hard-disk fluid",       "compression P/K_N=1e-05", "compression P/K_N=0.0001", "decompression P/K_N=5e-05",
      "probe theta=0 r/p0=1", "probe theta=90 r/p0=1",   "compression P/K_N=0.001",  "decompression P/K_N=0.0005",
      "probe theta=0 r/p0=1", "probe theta=90 r/p0=1"};
  EXPECT_EQ(labels, expected);
  EXPECT_EQ(plan[4].from, 3);
  EXPECT_EQ(plan[5].from, 3);
  EXPECT_EQ(plan[6].from, 2);
  EXPECT_EQ(plan[4].path_end, 5);
  EXPECT_EQ(plan[5].path_end, 6);
  EXPECT_NEAR(plan[8].scale_pressure, 5e-4 * s.material.k_n, 1e-9);
}

// Levels past the grid's last step map to the top state, whose path is planned once.
TEST(PathPlan, LevelsBetweenTheLastStepAndTheTopShareTheTopsPath) {
  const Scene s = parse_scene(
      "[material]\nF0 = 0\n[program]\nP_over_KN = 1e-5\nP_over_KN_max = 1.2e-3\nsteps_per_decade = 1\n"
      "[path]\ntype = \"probe\"\nat = [1e-3, 1.1e-3]\nstep = 1\nmax = 1\ndirections = [90]\n",
      "top.toml");
  const std::vector<Stage> plan = sample_plan(s, SampleType::cohesionless);
  ASSERT_EQ(plan.size(), 5u);  // fluid, 1e-5, 1e-4, 1e-3 (the top state), one probe state
  EXPECT_EQ(plan[4].from, 3);
  EXPECT_EQ(plan[4].branch, Branch::probe);
}

TEST(PathScene, BadPathsAreRefusedNamingTheKey) {
  const std::pair<const char*, const char*> bad[] = {
      {"step = 0.1\n", "path.type"},
      {"type = \"triaxial\"\n", "path.type"},
      {"type = \"biaxial\"\neta = 0.2\n", "path.eta"},
      {"type = \"biaxial\"\ndirections = [0]\n", "path.directions"},
      {"type = \"probe\"\ncycles = [0.5]\n", "path.cycles"},
      {"type = \"probe\"\ndirections = [0, 0]\n", "path.directions"},
      {"type = \"probe\"\ndirections = [360]\n", "path.directions"},
      {"type = \"biaxial\"\nstep = 0\n", "path.step"},
      {"type = \"biaxial\"\nstep = 2\n", "path.max"},
      {"type = \"biaxial\"\nOCR = 0.5\n", "path.OCR"},
      {"type = \"biaxial\"\nOCR = 2\n", "path.OCR"},  // below the program's start
      {"type = \"proportional\"\neta = 1\n", "path.eta"},
      {"type = \"biaxial\"\ncycles = [2]\n", "path.cycles"},
      {"type = \"biaxial\"\nfailure_strain = 0\n", "path.failure_strain"},
      {"type = \"biaxial\"\nstep = 1e-6\nmax = 1\n", "path.step"},
      {"type = \"biaxial\"\nsteps = 3\n", "path.steps"},
      {"type = \"biaxial\"\nat = [20]\n", "path.at"},  // above the program's top (its start here)
      {"type = \"biaxial\"\nat = []\n", "path.at"},
  };
  for (const auto& [text, key] : bad) {
    try {
      scene_with_path(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << text << " -> " << e.what();
    }
  }
}

// Short runs from a small cohesionless packing at P = 10.
class PathRuns : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("cohdem_path_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string file(Scene& s, const std::string& name) {
    s.output.directory = (dir_ / name).string();
    return sample_file(s, SampleId{SampleType::cohesionless, 1});
  }
  std::vector<StateRecord> states(const std::string& path) {
    std::vector<StateRecord> out;
    for (int k = 0; k < RunFile::state_count(path); ++k) out.push_back(RunFile::read_state(path, k));
    return out;
  }
  std::filesystem::path dir_;
};

TEST_F(PathRuns, ConstantPStatesReachTheirImposedStresses) {
  Scene s = scene_with_path("type = \"constant_p\"\nstep = 0.1\nmax = 0.2\n");
  const std::string path = file(s, "constant_p");
  const SampleOutcome out = run_sample(s, SampleId{SampleType::cohesionless, 1}, {});
  ASSERT_TRUE(out.complete) << out.message;
  const std::vector<StateRecord> st = states(path);
  ASSERT_EQ(st.size(), 4u);
  const double tol = s.equilibrium.stress * s.force_scale(10.0) / s.grains.d_max;
  for (int k = 2; k < 4; ++k) {
    const StateRecord& r = st[k];
    ASSERT_TRUE(r.equilibrated) << r.label;
    ASSERT_TRUE(r.path.on_path);
    EXPECT_FALSE(r.path.failed);
    EXPECT_LT(r.path.strain, s.path.failure_strain);
    EXPECT_NEAR(r.state.stress[0][0], 10.0 * (1 - 0.1 * (k - 1)), 2 * tol) << r.label;
    EXPECT_NEAR(r.state.stress[1][1], 10.0 * (1 + 0.1 * (k - 1)), 2 * tol) << r.label;
    EXPECT_EQ(r.state.cell.tilt, 0.0);
    EXPECT_NEAR(r.path.imposed[kCell22], 10.0 * (1 + 0.1 * (k - 1)), 1e-12);
  }
  // A deviator shortens the cell along the major stress.
  EXPECT_LT(st[3].state.cell.length[1] / st[3].state.cell.length[0],
            st[1].state.cell.length[1] / st[1].state.cell.length[0]);
}

// A simple shear tilts the cell at its imposed shear stress; what lays states out in a rectangle
// refuses such a state by name rather than write it wrongly.
TEST_F(PathRuns, SimpleShearHoldsItsShearStressInATiltedCell) {
  Scene s = scene_with_path("type = \"simple_shear\"\nstep = 0.1\nmax = 0.2\n");
  const std::string path = file(s, "simple_shear");
  ASSERT_TRUE(run_sample(s, SampleId{SampleType::cohesionless, 1}, {}).complete);
  const std::vector<StateRecord> st = states(path);
  ASSERT_EQ(st.size(), 4u);
  const double tol = s.equilibrium.stress * s.force_scale(10.0) / s.grains.d_max;
  for (int k = 2; k < 4; ++k) {
    ASSERT_TRUE(st[k].equilibrated) << st[k].label;
    EXPECT_NEAR(0.5 * (st[k].state.stress[0][1] + st[k].state.stress[1][0]), 10.0 * 0.1 * (k - 1), 2 * tol);
    EXPECT_NEAR(st[k].state.stress[1][1], 10.0, 2 * tol);
    EXPECT_EQ(st[k].state.cell.length[0], st[1].state.cell.length[0]);  // no lateral strain
    EXPECT_TRUE(is_sheared(st[k].state.cell));
  }
  EXPECT_LT(std::abs(st[2].state.cell.tilt), std::abs(st[3].state.cell.tilt));
  EXPECT_THROW(write_lammps_data((dir_ / "sheared.data").string(), st[3].state, "sheared"), InputFileError);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "sheared.data"));
}

// A deviator past the strength of a frictional packing (q / p = 0.9 with mu = 0.5) cannot be held:
// the state fails, its direction ends there, and the next direction starts from the start state.
TEST_F(PathRuns, AFailedProbeStateEndsItsDirectionAndAResumeGivesTheSameStates) {
  Scene s = scene_with_path("type = \"probe\"\nstep = 0.45\nmax = 1.8\ndirections = [90, 270]\nfailure_strain = 0.05\n");
  const std::string path = file(s, "probe");
  ASSERT_TRUE(run_sample(s, SampleId{SampleType::cohesionless, 1}, {}).complete);
  const std::vector<StateRecord> st = states(path);
  const std::vector<Stage> plan = sample_plan(s, SampleType::cohesionless);
  int failed = 0;
  for (size_t k = 2; k < st.size(); ++k) {
    ASSERT_TRUE(st[k].path.on_path);
    EXPECT_GT(st[k].stage, st[k - 1].stage);
    if (st[k].path.failed) {
      ++failed;
      EXPECT_FALSE(st[k].equilibrated);
      // Found at the first equilibrium check past the limit: a check interval (100 steps, 0.05 T0)
      // at the strain-rate cap (0.05 / T0) adds at most 0.0025.
      EXPECT_GT(st[k].path.strain, 0.05);
      EXPECT_LT(st[k].path.strain, 0.0526);
      // Nothing more of its direction: the next state, if any, opens the next direction.
      if (k + 1 < st.size()) {
        EXPECT_EQ(st[k + 1].stage, plan[st[k].stage].path_end);
      }
    } else {
      EXPECT_TRUE(st[k].equilibrated) << st[k].label;
      if (k + 1 < st.size() && plan[st[k + 1].stage].from < 0) {
        EXPECT_EQ(st[k + 1].stage, st[k].stage + 1);
      }
    }
  }
  EXPECT_EQ(failed, 2) << "both directions fail by q / p = 1.8";
  // The second direction's first state starts from the start state (state 1), not from the
  // failed one before it.
  size_t second = 0;
  for (size_t k = 2; k < st.size(); ++k)
    if (st[k].path.theta == 270 && second == 0) second = k;
  ASSERT_GT(second, 2u);
  EXPECT_NEAR(st[second].state.time - st[second].stage_time, st[1].state.time, 1e-9 * st[1].state.time);

  // The same run resumed from its first three states: the same states, bit for bit.
  Scene again = s;
  const std::string resumed = file(again, "probe_resumed");
  std::filesystem::create_directories(again.output.directory);
  RunFile::create(resumed, again.text);
  for (int k = 0; k < 3; ++k) RunFile::append(resumed, st[k], {});
  ASSERT_TRUE(run_sample(again, SampleId{SampleType::cohesionless, 1}, {}).complete);
  const std::vector<StateRecord> re = states(resumed);
  ASSERT_EQ(re.size(), st.size());
  for (size_t k = 0; k < st.size(); ++k) {
    EXPECT_EQ(re[k].stage, st[k].stage);
    EXPECT_EQ(re[k].state.particles.sx, st[k].state.particles.sx) << st[k].label;
    EXPECT_EQ(re[k].state.cell.length[1], st[k].state.cell.length[1]) << st[k].label;
  }
}

}  // namespace
}  // namespace cohdem
