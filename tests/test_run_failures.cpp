// How a run stops when it cannot go on: the finite-value watchdog (host/state/finite_watchdog.hpp)
// stops it at the first NaN, naming the step, the quantity and the disk; an input the run cannot
// use is a SceneError naming the key. Either way the failed state is not saved and the states
// saved before stay intact.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "disk_setup.hpp"
#include "host/io/run_file.hpp"
#include "host/protocol/loading_program.hpp"
#include "host/protocol/preparation.hpp"
#include "host/protocol/sample_run.hpp"
#include "host/state/finite_watchdog.hpp"
#include "host_setup.hpp"

namespace cohdem::test {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* kScene = R"(
[sample]
type = "type1"
N = 40
mc_sweeps = 5
[program]
P_star = 0.1
max_time = 1
[output]
progress_seconds = 1e9
)";

// The message of the NumericalFailure that `call` throws ("" and a failure when none).
template <class F>
std::string failure_of(F call) {
  try {
    call();
  } catch (const NumericalFailure& e) {
    return e.what();
  }
  ADD_FAILURE() << "no NumericalFailure";
  return "";
}

void expect_contains(const std::string& text, std::initializer_list<const char*> parts) {
  for (const char* part : parts)
    EXPECT_NE(text.find(part), std::string::npos) << "missing '" << part << "' in: " << text;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class RunFailures : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cohdem_run_failures_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Scene scene(const std::string& extra = "") const {
    Scene s = scene_of(kScene + extra);
    s.output.directory = dir_.string();
    return s;
  }
  fs::path dir_;
};

// The check itself: every total and cell value it reads, and the disk named from the particles.
TEST_F(RunFailures, NamesTheStepTheQuantityAndTheDisk) {
  DemCore core(ContactParams{}, neighbors_for(ContactParams{}));
  const PeriodicCell cell = square_cell(20.0);
  place(core, {{2, 2, 1, 1}, {10, 10, 1, 1}, {15, 5, 1, 1}, {5, 15, 1, 1}}, cell);
  StepTotals totals;
  CellState box;
  box.length[0] = box.length[1] = 20.0;
  double stress[2][2] = {{0, 0}, {0, 0}};
  check_finite_step(41, totals, box, stress, core.particles());  // all finite: nothing to say
  ParticleSnapshot p = copy_to_host(core.particles());
  p.vy[2] = kNaN;
  p.fx[3] = std::numeric_limits<double>::infinity();
  copy_to_device(p, core.particles());
  totals.kinetic_translation = kNaN;
  expect_contains(failure_of([&] { check_finite_step(42, totals, box, stress, core.particles()); }),
                  {"numerical failure at step 42", "kinetic energy (translation) = nan is not finite",
                   "disk 2 is the first of 2 disk(s) with a non-finite value (vy = nan)"});
  totals.kinetic_translation = 0.0;
  box.rate[1] = -std::numeric_limits<double>::infinity();
  expect_contains(failure_of([&] { check_finite_step(43, totals, box, stress, core.particles()); }),
                  {"step 43", "cell rate dL2/dt = -inf"});
  box.rate[1] = 0.0;
  stress[0][0] = kNaN;
  expect_contains(failure_of([&] { check_finite_step(44, totals, box, stress, core.particles()); }),
                  {"step 44", "stress sigma_11 = nan"});
}

// Two coincident disks have no normal direction: the step's forces are NaN, and the step stops.
TEST_F(RunFailures, NaNOfTheDynamicsStopsTheStep) {
  const Scene s = scene();
  Simulation sim(s, random_sample(s.grains, s.sample.n, s.sample.phi, 1), false);
  for (int k = 0; k < 3; ++k) sim.step();  // finite: nothing to say
  SystemState state = sim.snapshot();
  state.particles.sx[1] = state.particles.sx[0];
  state.particles.sy[1] = state.particles.sy[0];
  Simulation resumed(s, state, /*has_forces=*/true);
  expect_contains(failure_of([&] { resumed.step(); }),
                  {"numerical failure at step 4", "is not finite", "disk 0 is the first"});
}

// A state holding a NaN (a damaged run file) never reaches the kernels.
TEST_F(RunFailures, NonFiniteStartIsRefused) {
  const Scene s = scene();
  SystemState start = random_sample(s.grains, s.sample.n, s.sample.phi, 1);
  start.particles.sx[3] = kNaN;
  expect_contains(failure_of([&] { Simulation sim(s, start, false); }),
                  {"numerical failure at step 0", "the state to start from holds particles.sx[3] = nan"});
}

TEST_F(RunFailures, FirstNonFiniteNamesTheArrayAndIndex) {
  SystemState s;
  s.particles.resize(4);
  s.contacts.i = {0};
  s.contacts.j = {1};
  s.contacts.state = {2};
  s.contacts.normal_force = {1.0};
  s.contacts.tangential_force = {0.0};
  s.contacts.rolling_moment = {0.0};
  EXPECT_EQ(first_non_finite(s), "");
  s.contacts.tangential_force[0] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(first_non_finite(s), "contacts.tangential_force[0] = -inf");
  s.particles.mass[2] = kNaN;
  EXPECT_EQ(first_non_finite(s), "particles.mass[2] = nan");
  s.particles.omega[1] = kNaN;
  EXPECT_EQ(first_non_finite(s), "particles.omega[1] = nan");
  s = SystemState{};
  s.cell.rate[1] = kNaN;
  EXPECT_EQ(first_non_finite(s), "cell_rate[1] = nan");
}

// Two coincident disks have no normal direction: the forces of the first evaluation are NaN.
// The run file, holding the fluid saved before, is left exactly as it was.
TEST_F(RunFailures, FailedStateIsNotSavedAndEarlierStatesStayIntact) {
  const Scene s = scene();
  const SampleId id{SampleType::type1, 1};
  const std::vector<Stage> plan = sample_plan(s, id.type);
  StateRecord fluid;
  fluid.state = hard_disk_fluid(s.grains, s.sample.n, s.sample.phi, id.seed, s.sample.mc_sweeps);
  fluid.state.particles.sx[1] = fluid.state.particles.sx[0];
  fluid.state.particles.sy[1] = fluid.state.particles.sy[0];
  fluid.label = plan[0].label;
  fluid.stage = 0;
  fluid.equilibrated = true;
  const std::string path = sample_file(s, id);
  fs::create_directories(dir_);
  RunFile::create(path, s.text);
  RunFile::append(path, fluid, {});
  const std::string before = bytes_of(path);

  for (int attempt = 0; attempt < 2; ++attempt) {  // and again on resuming: the same stop
    SCOPED_TRACE(attempt);
    expect_contains(failure_of([&] { run_sample(s, id, SampleCallbacks{}); }),
                    {"state 1 (compression P*=0.1)", "numerical failure at step 0", "disk 0 is the first of",
                     "nothing of this state was saved", "keeps its 1 earlier state(s)"});
    EXPECT_EQ(bytes_of(path), before);
    EXPECT_FALSE(fs::exists(path + ".tmp"));
  }
  EXPECT_EQ(RunFile::state_count(path), 1);
}

// Random insertion cannot reach phi = 0.5 with 2000 of the default disks: a bad input naming
// sample.phi, and no run file left behind (it is created with its first state).
TEST_F(RunFailures, StalledPreparationIsABadInputAndWritesNothing) {
  Scene dense = scene();
  dense.sample.n = 2000;
  dense.sample.phi = 0.5;
  dense.sample.mc_sweeps = 0;
  try {
    run_sample(dense, SampleId{SampleType::type1, 1}, SampleCallbacks{});
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    expect_contains(
        e.what(), {"sample.phi = 0.5 cannot be reached", "random sequential insertion stalled", "a lower sample.phi"});
  }
  EXPECT_FALSE(fs::exists(sample_file(dense, SampleId{SampleType::type1, 1})));
}

// Contacts pressed at P = K_N overlap by about a diameter and pack far beyond the densest
// packing the check of N assumes: a sample of 10 disks then shrinks below the neighbor cutoff.
// A bad input (too few disks for this run) naming sample.N; the fluid saved before stays.
TEST_F(RunFailures, CellShrunkBelowTheCutoffNamesN) {
  const Scene s = scene("[material]\nK_N = 1e3\n[numerics]\ndt_fraction = 0.1\nlocal_damping = 0.3\n");
  Scene small = s;
  small.sample.n = 10;
  small.program.pressure = small.program.max_pressure = 1e3;  // P* = 1000: P = K_N
  small.program.max_time = 100;
  try {
    run_sample(small, SampleId{SampleType::type1, 1}, SampleCallbacks{});
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    expect_contains(
        e.what(), {"state 1 (compression", "sample.N = 10 is too small for this run", "below twice the neighbor cutoff",
                   "a larger sample.N", "nothing of this state was saved"});
  }
  EXPECT_EQ(RunFile::state_count(sample_file(small, SampleId{SampleType::type1, 1})), 1);
}

// A program at P* = 0 is that one relaxation (its steps once never ended: P0 10^(k/n) = 0).
TEST(ExtremeInputs, ProgramAtZeroPressureIsOneState) {
  const Scene s = scene_of("[sample]\nN = 100\n[program]\nP_star = 0\n");
  const std::vector<Stage> plan = sample_plan(s, SampleType::type1);
  ASSERT_EQ(plan.size(), 2u);  // the fluid, then the relaxation at P = 0
  EXPECT_EQ(plan[1].kind, Stage::Kind::relax);
  EXPECT_EQ(plan[1].pressure, 0.0);
}

// A very dilute fluid is prepared without a bin for every empty patch (once std::bad_alloc), and
// its first forces evaluate.
TEST(ExtremeInputs, DiluteFluidNeedsFewBins) {
  const Scene s = scene_of("[sample]\nN = 200\nphi = 1e-9\n[program]\nP_star = 0.1\n");
  const SystemState fluid = hard_disk_fluid(s.grains, s.sample.n, s.sample.phi, 1, 5);
  EXPECT_GT(fluid.cell.length[0], 1e4);
  EXPECT_LE(bins_per_side(fluid.cell.length[0], s.grains.d_max, s.sample.n), int(2 * std::sqrt(200.0) + 3));
  Simulation sim(s, fluid, false);
  EXPECT_EQ(sim.totals().interacting, 0);
}

}  // namespace
}  // namespace cohdem::test
