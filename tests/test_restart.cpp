// Restart: a run saved to a run file, read back and continued, ends bitwise equal to the run that
// never stopped.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "host/io/run_file.hpp"
#include "host_setup.hpp"

namespace cohdem::test {
namespace {

template <class T>
void expect_same_bits(const std::vector<T>& a, const std::vector<T>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(T))) << what;
}

TEST(Restart, ContinuesExactlyAsUninterruptedRun) {
  const Scene scene = scene_of(R"(
[material]
mu_R = 0.005
rolling_damping = 0.3
[sample]
N = 150
phi = 0.5
seed = 8
[program]
P_star = 1.0
[output]
timeseries_every = 100
)");
  const int half = 15000;
  Simulation straight = stress_controlled(scene);
  for (int k = 0; k < 2 * half; ++k) straight.step();

  Simulation first = stress_controlled(scene);
  for (int k = 0; k < half; ++k) first.step();
  const auto dir = std::filesystem::temp_directory_path() / ("cohdem_restart_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "run.h5").string();
  std::filesystem::remove(file);
  RunFile::create(file, scene.text);
  RunFile::append(file, StateRecord{first.snapshot(), "checkpoint", 0, false, {}, {}, 0.0, 0.0, {}, Branch::preparation, {}},
                  first.take_timeseries());

  const SystemState saved = RunFile::read_state(file, 0).state;
  Simulation resumed(scene, saved, /*has_forces=*/true);
  resumed.set_cell_control(stress_control_for(scene, scene.program.pressure, saved.particles));
  for (int k = 0; k < half; ++k) resumed.step();

  const SystemState a = straight.snapshot(), b = resumed.snapshot();
  EXPECT_GT(a.contacts.size(), 20);                            // compressed enough to be a contact network
  ParticleSnapshot::for_each_column([&](const auto& column) {  // every column of either table
    expect_same_bits(a.particles.*column.values, b.particles.*column.values, column.name);
  });
  ContactSnapshot::for_each_column(
      [&](const auto& column) { expect_same_bits(a.contacts.*column.values, b.contacts.*column.values, column.name); });
  EXPECT_EQ(0, std::memcmp(a.cell.length, b.cell.length, sizeof a.cell.length));
  EXPECT_EQ(0, std::memcmp(a.cell.rate, b.cell.rate, sizeof a.cell.rate));
  EXPECT_EQ(a.step, b.step);

  // The time series continues too: rows of the resumed half equal the straight run's.
  const auto straight_rows = straight.take_timeseries(), resumed_rows = resumed.take_timeseries();
  ASSERT_EQ(straight_rows.size(), 300u);
  ASSERT_EQ(resumed_rows.size(), 150u);
  for (size_t r = 0; r < resumed_rows.size(); ++r) {
    const TimeSeriesRow &x = straight_rows[150 + r], &y = resumed_rows[r];
    const double a_fields[] = {x.time, x.L1, x.L2, x.sigma1, x.sigma2, x.kinetic, x.max_force, x.max_moment, x.z};
    const double b_fields[] = {y.time, y.L1, y.L2, y.sigma1, y.sigma2, y.kinetic, y.max_force, y.max_moment, y.z};
    for (int f = 0; f < 9; ++f) ASSERT_EQ(a_fields[f], b_fields[f]) << "row " << r << " field " << f;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cohdem::test
