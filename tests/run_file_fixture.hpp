#pragma once
// What the run file's tests share: records and rows whose every value derives from a seed, bitwise
// comparisons, files read and written as bytes, the check of an error's words, and a fixture with a
// scratch folder that checks every HDF5 object was closed.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <stdlib.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "host/io/run_file.hpp"

namespace cohdem::run_file_test {

namespace fs = std::filesystem;

// A state whose every value derives from `seed`, with awkward finite doubles (-0, subnormal,
// the extremes) among them so that any conversion would show. (NaN and infinities are refused:
// NonFiniteStateIsRefusedAndFileUnchanged.)
inline StateRecord make_record(int seed, int n_particles, int n_contacts) {
  std::mt19937_64 rng(1000 + seed);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  StateRecord r;
  ParticleSnapshot& p = r.state.particles;
  p.resize(n_particles);
  ParticleSnapshot::for_each_column([&](const auto& column) {  // every column of the table
    for (auto& x : p.*column.values) x = u(rng);
  });
  // What a loaded state must satisfy (state_checks.hpp): positive sizes, positions in [0, 1).
  for (auto* column : {&p.diameter, &p.mass, &p.inertia})
    for (double& x : *column) x = std::abs(x) + 0.1;
  for (auto* column : {&p.sx, &p.sy})
    for (double& x : *column) x = (x + 10.0) / 20.0 * 0.999;
  if (n_particles >= 4) {
    p.fx[0] = p.sx[0] = -0.0;
    p.fx[1] = p.sy[1] = std::numeric_limits<double>::denorm_min();
    p.fx[2] = std::numeric_limits<double>::max();
    p.fx[3] = std::numeric_limits<double>::lowest();
  }
  // Distinct pairs i < j, sorted, in every valid state of the bit set.
  ContactSnapshot& c = r.state.contacts;
  std::uniform_int_distribution<int> index(0, std::max(0, n_particles - 1)), state(0, 4);
  const unsigned char states[5] = {1, 2, 6, 10, 14};
  std::set<std::pair<int, int>> pairs;
  while (int(pairs.size()) < n_contacts) {
    const int a = index(rng), b = index(rng);
    if (a != b) pairs.insert({std::min(a, b), std::max(a, b)});
  }
  for (const auto& pair : pairs) {
    const int i = pair.first, j = pair.second;  // named, not bound: a lambda captures them
    ContactSnapshot::for_each_column([&](const auto& column) {  // every column: disks, state bits, values
      using T = typename std::decay_t<decltype(column)>::value_type;
      if constexpr (std::is_same_v<T, int>) {
        (c.*column.values).push_back(column.values == &ContactSnapshot::i ? i : j);
      } else if constexpr (std::is_same_v<T, unsigned char>) {
        (c.*column.values).push_back(states[state(rng)]);
      } else {
        (c.*column.values).push_back(u(rng));
      }
    });
  }
  r.state.cell.length[0] = 40 + u(rng);
  r.state.cell.length[1] = 40 + u(rng);
  r.state.cell.rate[0] = u(rng);
  r.state.cell.rate[1] = u(rng);
  r.state.time = 1e3 * seed + u(rng);
  r.state.step = 123456789012LL + seed;
  r.state.pressure = 0.01 * std::pow(10.0, seed / 8.0);
  for (auto& row : r.state.stress)
    for (double& x : row) x = u(rng);
  r.label = "P*=" + std::to_string(r.state.pressure) + " (state " + std::to_string(seed) + ")";
  r.criteria = {seed % 2 == 0, seed % 3 == 0, true, seed % 5 != 0};
  r.equilibrated = r.criteria.all();
  r.wall_seconds = 1.5 * seed + 0.25;
  return r;
}

// Rows that go with state `seed`: 0, 1 or 2 of them.
inline std::vector<TimeSeriesRow> make_rows(int seed) {
  std::vector<TimeSeriesRow> rows;
  for (int k = 0; k < seed % 3; ++k) {
    const double b = 100.0 * seed + k;
    rows.push_back({b, b + 0.1, b + 0.2, b + 0.3, b + 0.4, b + 0.5, b + 0.6, b + 0.7, b + 0.8});
  }
  return rows;
}

template <class T>
inline void expect_bitwise(const std::vector<T>& a, const std::vector<T>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_TRUE(a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0) << what;
}

// "00007": the name of a state's group and of its file.
inline std::string run_file_state_name(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%05d", index);
  return name;
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline void expect_same(const StateRecord& a, const StateRecord& b) {
  ParticleSnapshot::for_each_column([&](const auto& column) {
    expect_bitwise(a.state.particles.*column.values, b.state.particles.*column.values, column.name);
  });
  ContactSnapshot::for_each_column([&](const auto& column) {
    expect_bitwise(a.state.contacts.*column.values, b.state.contacts.*column.values, column.name);
  });
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(same_bits(a.state.cell.length[k], b.state.cell.length[k]));
    EXPECT_TRUE(same_bits(a.state.cell.rate[k], b.state.cell.rate[k]));
    for (int l = 0; l < 2; ++l) EXPECT_TRUE(same_bits(a.state.stress[k][l], b.state.stress[k][l]));
  }
  EXPECT_TRUE(same_bits(a.state.time, b.state.time));
  EXPECT_EQ(a.state.step, b.state.step);
  EXPECT_TRUE(same_bits(a.state.pressure, b.state.pressure));
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.equilibrated, b.equilibrated);
  EXPECT_EQ(a.criteria.force, b.criteria.force);
  EXPECT_EQ(a.criteria.moment, b.criteria.moment);
  EXPECT_EQ(a.criteria.stress, b.criteria.stress);
  EXPECT_EQ(a.criteria.kinetic, b.criteria.kinetic);
  EXPECT_TRUE(same_bits(a.wall_seconds, b.wall_seconds));
}

inline void expect_rows(const std::vector<TimeSeriesRow>& got, const std::vector<TimeSeriesRow>& want) {
  ASSERT_EQ(got.size(), want.size());
  EXPECT_TRUE(got.empty() || std::memcmp(got.data(), want.data(), got.size() * sizeof(TimeSeriesRow)) == 0);
}

inline std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

// Expects `call` to throw std::runtime_error whose message contains the path and `words`.
template <class F>
inline void expect_error(F call, const std::string& path, const std::string& words) {
  try {
    call();
    ADD_FAILURE() << "no exception for " << path;
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(words), std::string::npos) << msg;
  }
}

class RunFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string templ = (fs::temp_directory_path() / "cohdem_run_file_XXXXXX").string();
    ASSERT_NE(::mkdtemp(templ.data()), nullptr);
    dir_ = templ;
  }
  void TearDown() override {
    // Every HDF5 file and object opened by the run file was closed again.
    EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0);
    fs::remove_all(dir_);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

const std::string kScene = "# scene\n[material]\nmu = 0.5\n[program]\nlabel = \"P* \xE2\x89\xA5 0.01\"\n";

}  // namespace cohdem::run_file_test
