// Sample preparation and loading programs (MODEL.md section 6): the plan of stages, the hard-disk
// fluid, Maxwell velocities, cluster counting, and short runs of each preparation and program.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "host/io/run_file.hpp"
#include "host/protocol/campaign.hpp"
#include "host/protocol/loading_program.hpp"
#include "host/protocol/preparation.hpp"
#include "host/protocol/sample_run.hpp"
#include "host/state/state_summary.hpp"
#include "kernels/periodic_cell.hpp"

namespace cohdem {
namespace {

Scene scene_of(const std::string& text) { return parse_scene(text, "test.toml"); }

TEST(Plan, DefaultProgramHas25StepsUpAndTheSameDown) {
  const Scene s = load_scene(std::string(COHDEM_SOURCE_DIR) + "/scenes/default.toml");
  const std::vector<Stage> plan = sample_plan(s, SampleType::type2);
  ASSERT_EQ(plan[0].kind, Stage::Kind::fluid);
  ASSERT_EQ(plan[1].kind, Stage::Kind::aggregate);
  ASSERT_EQ(plan[2].pressure, 0.0);  // equilibrium under P* = 0 first
  const int first = first_program_stage(plan);
  ASSERT_EQ(first, 3);
  EXPECT_DOUBLE_EQ(plan[first].pressure, 0.01);
  int up = 0, down = 0;
  for (int k = first + 1; k < int(plan.size()); ++k) {
    const double ratio = plan[k].pressure / plan[k - 1].pressure;
    if (plan[k].branch == Branch::compression) {
      ++up;
      EXPECT_NEAR(ratio, std::pow(10.0, 0.125), 1e-12);
    } else {
      ASSERT_EQ(plan[k].branch, Branch::decompression);
      ++down;
      EXPECT_NEAR(ratio, std::pow(10.0, -0.125), 1e-12);
      EXPECT_DOUBLE_EQ(plan[k].pressure, plan[2 * (first + up) - k].pressure);  // the same steps reversed
    }
  }
  EXPECT_EQ(up, 25);
  EXPECT_EQ(down, 25);
  EXPECT_NEAR(plan[first + up].pressure, 13.33, 0.01);
  EXPECT_DOUBLE_EQ(plan.back().pressure, 0.01);
}

TEST(Plan, CycleUnloadsToTheStartAndReloadsPastThePreviousMaximum) {
  const Scene s = scene_of("[program]\nP_star = 0.01\nP_star_max = 1\nsteps_per_decade = 1\ncycles = [0.1]\n");
  const std::vector<Stage> plan = sample_plan(s, SampleType::type1);
  std::vector<std::string> labels;
  for (const Stage& st : plan) labels.push_back(st.label);
  const std::vector<std::string> expected = {"hard-disk fluid", "compression P*=0.01", "compression P*=0.1",
                                             "unload P*=0.01",  "reload P*=0.1",       "compression P*=1"};
  EXPECT_EQ(labels, expected);
  // What a reader of the run file recovers from the labels alone: each stage's branch.
  std::vector<Branch> branches;
  for (const Stage& st : plan) {
    EXPECT_EQ(branch_of_label(st.label), st.branch) << st.label;
    if (branches.empty() || branches.back() != st.branch) branches.push_back(st.branch);
  }
  EXPECT_EQ(branches, (std::vector<Branch>{Branch::preparation, Branch::compression, Branch::unload, Branch::reload,
                                           Branch::compression}));
}

TEST(Plan, CohesionlessCycleGoesUpAndBack) {
  const Scene s = load_scene(std::string(COHDEM_SOURCE_DIR) + "/scenes/cohesionless_cycle.toml");
  const std::vector<Stage> plan = sample_plan(s, SampleType::cohesionless);
  const int first = first_program_stage(plan);
  EXPECT_DOUBLE_EQ(plan[first].pressure / s.material.k_n, 1e-5);
  double top = 0;
  for (const Stage& st : plan) top = std::max(top, st.pressure);
  EXPECT_NEAR(top / s.material.k_n, 1.33e-3, 0.01e-3);
  EXPECT_DOUBLE_EQ(plan.back().pressure, plan[first].pressure);
}

TEST(Preparation, HardDiskFluidHasNoOverlapAndIsNotTheRsaStructure) {
  GrainsSpec g;
  const SystemState rsa = hard_disk_fluid(g, 300, 0.36, 7, 0);
  const SystemState fluid = hard_disk_fluid(g, 300, 0.36, 7, 50);
  const SystemState again = hard_disk_fluid(g, 300, 0.36, 7, 50);
  const ParticleSnapshot& p = fluid.particles;
  double area = 0;
  for (double d : p.diameter) area += M_PI * d * d / 4;
  EXPECT_NEAR(area / (fluid.cell.length[0] * fluid.cell.length[1]), 0.36, 1e-12);
  const double side = fluid.cell.length[0];
  for (int a = 0; a < p.size(); ++a) {
    for (int b = a + 1; b < p.size(); ++b) {
      const double dx = side * PeriodicCell::wrap_reduced(p.sx[b] - p.sx[a]);
      const double dy = side * PeriodicCell::wrap_reduced(p.sy[b] - p.sy[a]);
      ASSERT_GE(std::hypot(dx, dy), 0.5 * (p.diameter[a] + p.diameter[b])) << a << " " << b;
    }
  }
  // Sweeps move the disks by several diameters' worth in total; the same seed gives the same fluid.
  std::vector<double> da = rsa.particles.diameter, db = p.diameter;
  std::sort(da.begin(), da.end());
  std::sort(db.begin(), db.end());
  EXPECT_EQ(da, db);  // the same disks
  EXPECT_NE(rsa.particles.sx, p.sx);
  EXPECT_EQ(p.sx, again.particles.sx);
  EXPECT_EQ(p.sy, again.particles.sy);
}

TEST(Preparation, RefusesASolidFractionRandomAdditionCannotReach) {
  EXPECT_THROW(hard_disk_fluid(GrainsSpec{}, 200, 0.8, 1, 0), std::runtime_error);
}

TEST(Preparation, MaxwellVelocitiesHaveZeroMomentumAndTheMeanSquare) {
  SystemState st = hard_disk_fluid(GrainsSpec{}, 500, 0.3, 3, 0);
  maxwell_velocities(st.particles, 0.3, 3);
  const ParticleSnapshot& p = st.particles;
  double px = 0, py = 0, v2 = 0, m = 0;
  for (int k = 0; k < p.size(); ++k) {
    px += p.mass[k] * p.vx[k];
    py += p.mass[k] * p.vy[k];
    v2 += p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k];
    m += p.mass[k];
  }
  EXPECT_NEAR(px / m, 0.0, 1e-14);
  EXPECT_NEAR(py / m, 0.0, 1e-14);
  EXPECT_NEAR(v2 / p.size(), 0.09, 1e-12);
  for (int k = 0; k < p.size(); ++k) EXPECT_EQ(p.omega[k], 0.0);
}

// sample.agitation = "translation_rotation": the same translations, and rotations in
// equipartition, <I omega^2> = <m |v|^2> / 2 (5000 disks: a relative sampling error near 2%).
TEST(Preparation, MaxwellRotationsAreInEquipartitionAndLeaveTheTranslations) {
  SystemState a = hard_disk_fluid(GrainsSpec{}, 5000, 0.3, 4, 0), b = a;
  maxwell_velocities(a.particles, 0.3, 4);
  maxwell_velocities(b.particles, 0.3, 4, /*rotation=*/true);
  const ParticleSnapshot& p = b.particles;
  EXPECT_EQ(a.particles.vx, p.vx);
  EXPECT_EQ(a.particles.vy, p.vy);
  double translation = 0, rotation = 0, spin = 0, inertia = 0;
  for (int k = 0; k < p.size(); ++k) {
    const double moment = p.mass[k] * p.diameter[k] * p.diameter[k] / 8.0;
    translation += p.mass[k] * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]);
    rotation += moment * p.omega[k] * p.omega[k];
    spin += moment * p.omega[k];
    inertia += moment;
  }
  EXPECT_NEAR(rotation / translation, 0.5, 0.05);
  // No preferred sense of rotation: the mean angular velocity, weighted by inertia, is within
  // 4 standard errors of zero.
  const double omega_rms = std::sqrt(rotation / inertia);
  EXPECT_LT(std::abs(spin / inertia), 4.0 * omega_rms / std::sqrt(double(p.size())));
}

TEST(Preparation, ClusterCountUnionsThroughPairs) {
  ContactSnapshot c;
  c.i = {0, 1, 3};
  c.j = {1, 2, 4};
  EXPECT_EQ(cluster_count(6, c), 3);  // {0,1,2}, {3,4}, {5}
  c.i.push_back(2);
  c.j.push_back(5);
  c.i.push_back(4);
  c.j.push_back(5);
  EXPECT_EQ(cluster_count(6, c), 1);
  EXPECT_EQ(cluster_count(4, ContactSnapshot{}), 4);
}

TEST(Summary, CoordinationSplitBySign) {
  SystemState st;
  st.particles.resize(4);
  st.particles.diameter = {1, 1, 1, 1};
  st.cell.length[0] = st.cell.length[1] = 4;
  st.contacts.i = {0, 0, 1, 2};
  st.contacts.j = {1, 2, 3, 3};
  st.contacts.state = {kContact, kContact, kDistant, kContact};
  st.contacts.normal_force = {0.5, -0.2, -0.1, 1e-9};
  const StateSummary s = summarize(st, 1e-6);
  EXPECT_DOUBLE_EQ(s.phi, M_PI / 16);
  EXPECT_DOUBLE_EQ(s.z, 2.0);
  EXPECT_DOUBLE_EQ(s.z_plus, 0.5);
  EXPECT_DOUBLE_EQ(s.z_minus, 1.0);
  EXPECT_DOUBLE_EQ(s.z_zero, 0.5);
  EXPECT_EQ(s.distant, 1);
}

// Records what the sample runner tells its observers; attaches a marked moduli record to the
// states of the compression branch.
struct RecordingObserver : StateObserver {
  std::vector<std::string> events;
  std::string name() const override { return "recorder"; }
  void before_save(const SavedState& s, StateAttachments& attached) override {
    events.push_back(fmt::format("before {} {}", s.index, s.record.label));
    if (s.stage.branch != Branch::compression) return;
    ModuliResult m;
    m.bulk = 1000.0 + s.index;
    attached.moduli = m;
  }
  void after_save(const SavedState& s) override { events.push_back(fmt::format("after {}", s.index)); }
  std::string sample_complete(const Scene&, const std::string& run_file) override {
    events.push_back("complete " + run_file);
    return "recorder: done";
  }
};

// Short runs: every relaxation state saved meets the criteria, Phi grows along the compression.
class ShortRuns : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("cohdem_program_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::vector<StateRecord> run(const std::string& text, SampleType type) {
    Scene s = scene_of(text + "[output]\nprogress_seconds = 1e9\n");
    s.output.directory = dir_.string();
    SampleCallbacks cb;
    auto recorder = std::make_shared<RecordingObserver>();
    cb.observers.push_back(recorder);
    const SampleOutcome out = run_sample(s, SampleId{type, 1}, cb);
    EXPECT_TRUE(out.complete) << out.message;
    std::vector<StateRecord> states;
    const std::string path = sample_file(s, SampleId{type, 1});
    for (int k = 0; k < RunFile::state_count(path); ++k) states.push_back(RunFile::read_state(path, k));
    // The observer saw each state before and after its write, in order, and the end once; what
    // it attached was stored with the state; its message on the end reached the outcome.
    std::vector<std::string> expected;
    for (int k = 0; k < int(states.size()); ++k) {
      expected.push_back(fmt::format("before {} {}", k, states[k].label));
      expected.push_back(fmt::format("after {}", k));
    }
    expected.push_back("complete " + path);
    EXPECT_EQ(recorder->events, expected);
    for (int k = 0; k < int(states.size()); ++k) {
      const bool attached = states[k].branch == Branch::compression;
      EXPECT_EQ(RunFile::has_moduli(path, k), attached) << states[k].label;
      if (attached && RunFile::has_moduli(path, k)) {
        EXPECT_EQ(RunFile::read_moduli(path, k).bulk, 1000.0 + k);
      }
    }
    EXPECT_NE(out.message.find("recorder: done"), std::string::npos) << out.message;
    EXPECT_EQ(out.observer_seconds.size(), 1u);
    if (!out.observer_seconds.empty()) {
      EXPECT_EQ(out.observer_seconds[0].first, "recorder");
    }
    for (const StateRecord& r : states) {
      EXPECT_TRUE(r.equilibrated) << r.label;
      if (r.stage >= 2 || (type != SampleType::type2 && r.stage == 1)) {
        EXPECT_TRUE(r.criteria.all()) << r.label;
      }
    }
    return states;
  }
  std::filesystem::path dir_;
};

// The cell of the former default (cell_mass = 1 in (F1 / a) T0^2): with the massless default the
// type-2 case's relaxation at P* = 0 ran past this test's 30-minute limit (docs/ACCURACY.md, Open).
// `numerics`: more keys of [numerics].
std::string cohesive(const std::string& numerics = "") {
  return "[material]\nmu_R = 0.005\ntangential_damping = 0.3\nrolling_damping = 0.3\n"
         "[numerics]\ndt_fraction = 0.1\nlocal_damping = 0.3\ncell_mass = 1.0\n" +
         numerics + "[sample]\nN = 200\nmc_sweeps = 20\n";
}

// At P* = 0 nothing opposes the cell's motion in this floppy aggregate (the stress stays within
// 3e-7 F0 / a of 0), so an undamped cell coasts on at the strain rate of the first transient and
// the relaxation lasts until the network goes taut: 640 T0 and 420 s. The cell's damping (1 / T0)
// stops the coasting in 62 T0; it acts only while the cell moves, so every saved state still
// meets the criteria at its pressure (docs/ACCURACY.md, "A slow P* = 0 relaxation: a cell that coasts").
TEST_F(ShortRuns, Type2AggregatesIntoOneClusterThenCompressesAndKeepsItsDensity) {
  const auto states = run(cohesive("cell_damping = 1.0\n") +
                              "[program]\nP_star = 0.01\nP_star_max = 0.1\nsteps_per_decade = 2\ndecompress = true\n",
                          SampleType::type2);
  ASSERT_EQ(states.size(), 8u);  // fluid, aggregated, P*=0, 0.01, 0.0316, 0.1, 0.0316, 0.01
  EXPECT_EQ(cluster_count(200, states[1].state.contacts), 1);
  double top = 0;
  top = states[3].summary.phi;
  for (size_t k = 4; k <= 5; ++k) {
    EXPECT_GE(states[k].summary.phi, states[k - 1].summary.phi - 1e-4) << states[k].label;
    top = std::max(top, states[k].summary.phi);
  }
  for (size_t k = 6; k < states.size(); ++k)
    EXPECT_GT(states[k].summary.phi, 0.99 * top) << states[k].label;  // cohesive: little swelling
}

TEST_F(ShortRuns, Type1CompressesFromTheFluidAtRest) {
  const auto states =
      run(cohesive() + "[program]\nP_star = 0.01\nP_star_max = 0.1\nsteps_per_decade = 1\n", SampleType::type1);
  ASSERT_EQ(states.size(), 3u);
  EXPECT_GT(states[2].summary.phi, states[1].summary.phi);
  EXPECT_GT(states[1].summary.phi, 0.36);
}

TEST_F(ShortRuns, CohesionlessCycleIsNearlyReversible) {
  const auto states =
      run("[material]\nF0 = 0\ntangential_damping = 0.3\n[numerics]\ndt_fraction = 0.1\nlocal_damping = 0.3\n"
          "[sample]\nN = 200\nmc_sweeps = 20\n"
          "[program]\nP_over_KN = 1e-5\nP_over_KN_max = 1e-4\nsteps_per_decade = 2\ndecompress = true\n",
          SampleType::cohesionless);
  ASSERT_EQ(states.size(), 6u);  // fluid, 1e-5, 3.16e-5, 1e-4, 3.16e-5, 1e-5
  EXPECT_GT(states[3].summary.phi, states[1].summary.phi);
  EXPECT_NEAR(states[5].summary.phi, states[1].summary.phi, 0.01);
  EXPECT_NEAR(states[4].summary.phi, states[2].summary.phi, 0.01);
}

// sample.gas_V0_over_VP: the cohesionless compression starts from a gas whose kinetic energy (10
// steps in, 0.0016 T0: few collisions yet) is that of its Maxwell velocities, sum m |v|^2 / 2 with
// <|v|^2> = (gas_V0_over_VP a / T0)^2; at rest, the energy that the first steps give the disks
// is far below that. (That the gas then reaches its equilibrium: docs/VALIDATION.md's runs.)
TEST_F(ShortRuns, CohesionlessGasStartsWithItsMaxwellEnergy) {
  for (const double gas : {0.0, 10.0}) {
    std::filesystem::remove_all(dir_);
    Scene s =
        scene_of(fmt::format("[material]\nF0 = 0\n[numerics]\ndt_fraction = 0.1\nlocal_damping = 0.3\n"
                             "[sample]\nN = 100\n"
                             "mc_sweeps = 20\ngas_V0_over_VP = {}\n[program]\nP_over_KN = 1e-5\nmax_time = 0.1\n"
                             "on_failure = \"continue\"\n"
                             "[output]\nprogress_seconds = 1e9\ntimeseries_every = 10\n",
                             gas));
    s.output.directory = dir_.string();
    const SampleId id{SampleType::cohesionless, 1};
    const SampleOutcome out = run_sample(s, id, {});
    ASSERT_TRUE(out.complete) << out.message;
    const std::string path = sample_file(s, id);
    const StateRecord fluid = RunFile::read_state(path, 0);
    const std::vector<TimeSeriesRow> rows = RunFile::read_timeseries(path);
    ASSERT_FALSE(rows.empty());
    double mass = 0;
    for (double m : fluid.state.particles.mass) mass += m;
    const double v0 = 10.0 * s.grains.d_max / s.inertial_time();  // the gas's V0 = 10 V_P
    const double maxwell = 0.5 * mass * v0 * v0;
    if (gas > 0) {
      EXPECT_NEAR(rows.front().kinetic / maxwell, 1.0, 0.3);  // 100 disks: ~14% sampling error
    } else {
      EXPECT_LT(rows.front().kinetic, 1e-6 * maxwell);
    }
  }
}

// A state that misses equilibrium within its budget is saved marked as such; the sample stops
// there (and a rerun does not go on from it) or goes on, as the scene says.
TEST_F(ShortRuns, AStateOutOfBudgetIsMarkedAndStopsOrContinuesAsTheSceneSays) {
  for (const char* policy : {"stop", "continue"}) {
    std::filesystem::remove_all(dir_);
    Scene s = scene_of(cohesive() + "[program]\nP_star = 0.01\nP_star_max = 0.0316\nsteps_per_decade = 2\n" +
                       "max_time = 0.05\non_failure = \"" + policy + "\"\n[output]\nprogress_seconds = 1e9\n");
    s.sample.n = 100;
    s.output.directory = dir_.string();
    const SampleId id{SampleType::type1, 1};
    const SampleOutcome out = run_sample(s, id, {});
    const std::string path = sample_file(s, id);
    const StateRecord first = RunFile::read_state(path, 1);
    EXPECT_FALSE(first.equilibrated) << policy;
    EXPECT_FALSE(first.criteria.all()) << policy;
    if (std::string(policy) == "stop") {
      EXPECT_TRUE(out.failed);
      EXPECT_FALSE(out.complete);
      EXPECT_EQ(RunFile::state_count(path), 2);
      const SampleOutcome again = run_sample(s, id, {});  // resuming does not accept it either
      EXPECT_TRUE(again.failed);
      EXPECT_NE(again.message.find("missed its goal"), std::string::npos) << again.message;
      EXPECT_EQ(RunFile::state_count(path), 2);
    } else {
      EXPECT_TRUE(out.complete);
      EXPECT_EQ(RunFile::state_count(path), 3);
    }
  }
}

TEST_F(ShortRuns, CampaignAveragesEachStateOverTheSamples) {
  Scene s = scene_of(cohesive() +
                     "[program]\nP_star = 0.01\nP_star_max = 0.0316\nsteps_per_decade = 2\n"
                     "[output]\nprogress_seconds = 1e9\n");
  s.sample.n = 100;
  s.sample.samples = 2;
  s.sample.seed = 5;
  s.output.directory = dir_.string();
  const std::vector<SampleId> ids = campaign_samples(s);
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(ids[1].seed, 6u);
  std::vector<std::vector<double>> phi(2);
  for (int q = 0; q < 2; ++q) {
    ASSERT_TRUE(run_sample(s, ids[q], {}).complete);
    const std::string path = sample_file(s, ids[q]);
    for (int k = 1; k < RunFile::state_count(path); ++k) phi[q].push_back(RunFile::read_state(path, k).summary.phi);
  }
  const std::vector<CampaignRow> rows = campaign_rows(s);
  ASSERT_EQ(rows.size(), 2u);  // P* = 0.01 and 0.0316
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].samples, 2);
    EXPECT_EQ(rows[k].equilibrated, 2);
    EXPECT_NEAR(rows[k].phi_mean, 0.5 * (phi[0][k] + phi[1][k]), 1e-15);
    EXPECT_NEAR(rows[k].phi_std, std::abs(phi[0][k] - phi[1][k]) / std::sqrt(2.0), 1e-15);
  }
  EXPECT_NE(phi[0][0], phi[1][0]);  // different seeds, different samples
  const std::string csv = write_campaign_summary(s, rows);
  EXPECT_TRUE(std::filesystem::exists(csv));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "campaign.h5"));
}

}  // namespace
}  // namespace cohdem
