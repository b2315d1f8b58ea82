// Run file: bitwise round trip, refusal to overwrite, clear errors on bad input, and survival of
// a SIGKILL at a random moment of an append.
#include "host/io/run_file.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <set>
#include <thread>
#include <type_traits>

#include "host/io/file_seal.hpp"
#include "host/io/run_file_hdf5.hpp"
#include "host/state/finite_watchdog.hpp"
#include "run_file_fixture.hpp"

namespace cohdem {
namespace {

using namespace run_file_test;
namespace fs = std::filesystem;


TEST_F(RunFileTest, ThreeStatesRoundTripBitwise) {
  const std::string file = path("run.h5");
  RunFile::create(file, kScene);
  EXPECT_EQ(RunFile::state_count(file), 0);
  EXPECT_TRUE(RunFile::read_timeseries(file).empty());
  std::vector<TimeSeriesRow> all_rows;
  for (int k = 0; k < 3; ++k) {
    RunFile::append(file, make_record(k + 1, 50 + k, 80 + 3 * k), make_rows(k + 1));
    const auto rows = make_rows(k + 1);
    all_rows.insert(all_rows.end(), rows.begin(), rows.end());
  }
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  ASSERT_EQ(RunFile::state_count(file), 3);
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    expect_same(RunFile::read_state(file, k), make_record(k + 1, 50 + k, 80 + 3 * k));
  }
  ASSERT_EQ(all_rows.size(), 3u);  // 1 + 2 + 0 rows: an empty batch is fine too
  expect_rows(RunFile::read_timeseries(file), all_rows);
  EXPECT_EQ(RunFile::scene_text(file), kScene);
}

TEST_F(RunFileTest, ZeroContactsAndEmptyScene) {
  const std::string file = path("empty.h5");
  RunFile::create(file, "");
  const StateRecord none = make_record(7, 10, 0), single = make_record(8, 1, 0);
  RunFile::append(file, none, {});
  RunFile::append(file, single, make_rows(8));
  ASSERT_EQ(RunFile::state_count(file), 2);
  const StateRecord back = RunFile::read_state(file, 0);
  EXPECT_EQ(back.state.contacts.size(), 0);
  EXPECT_EQ(back.state.particles.size(), 10);
  expect_same(back, none);
  expect_same(RunFile::read_state(file, 1), single);
  expect_rows(RunFile::read_timeseries(file), make_rows(8));
  EXPECT_EQ(RunFile::scene_text(file), "");
  // A state without a disk is what a reader calls damaged: never written.
  try {
    RunFile::append(file, make_record(9, 0, 0), {});
    ADD_FAILURE() << "a state without a disk was saved";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("holds no disk"), std::string::npos) << e.what();
  }
  EXPECT_EQ(RunFile::state_count(file), 2);
}

TEST_F(RunFileTest, CreateRefusesAnExistingPath) {
  const std::string other = path("notes.txt");
  write_bytes(other, "precious\n");
  expect_error([&] { RunFile::create(other, kScene); }, other, "already exists");
  EXPECT_EQ(bytes_of(other), "precious\n");

  const std::string file = path("run.h5");
  RunFile::create(file, kScene);
  RunFile::append(file, make_record(1, 5, 3), make_rows(1));
  const std::string before = bytes_of(file);
  expect_error([&] { RunFile::create(file, "other scene"); }, file, "already exists");
  EXPECT_EQ(bytes_of(file), before);
  EXPECT_EQ(RunFile::state_count(file), 1);

  expect_error([&] { RunFile::create(path("no/such/dir/run.h5"), kScene); }, path("no/such/dir/run.h5"),
               "cannot be written");
}

TEST_F(RunFileTest, BadIndexNamesTheValidRange) {
  const std::string file = path("run.h5");
  RunFile::create(file, kScene);
  try {
    RunFile::read_state(file, 0);
    ADD_FAILURE() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("no state"), std::string::npos) << e.what();
  }
  RunFile::append(file, make_record(1, 5, 3), {});
  RunFile::append(file, make_record(2, 5, 3), {});
  for (int bad : {-1, 2, 99}) {
    try {
      RunFile::read_state(file, bad);
      ADD_FAILURE() << "no exception for index " << bad;
    } catch (const std::out_of_range& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("0 to 1"), std::string::npos) << msg;
      EXPECT_NE(msg.find(std::to_string(bad)), std::string::npos) << msg;
    }
  }
}

TEST_F(RunFileTest, MissingNonHdf5AndForeignFilesAreReportedClearly) {
  const std::string missing = path("missing.h5");
  expect_error([&] { RunFile::state_count(missing); }, missing, "no such file");
  expect_error([&] { RunFile::append(missing, make_record(1, 4, 1), {}); }, missing, "no such file");

  const std::string junk = path("junk.h5");
  std::mt19937 rng(3);
  std::string bytes(4096, '\0');
  for (char& b : bytes) b = char(rng());
  write_bytes(junk, bytes);
  expect_error([&] { RunFile::state_count(junk); }, junk, "not a cohdem run file");
  expect_error([&] { RunFile::read_timeseries(junk); }, junk, "not a cohdem run file");
  expect_error([&] { RunFile::append(junk, make_record(1, 4, 1), {}); }, junk, "not a cohdem run file");
  EXPECT_EQ(bytes_of(junk), bytes);  // a failed append leaves the file alone
  EXPECT_FALSE(fs::exists(junk + ".tmp"));

  // A valid HDF5 file that is not ours.
  const std::string foreign = path("foreign.h5");
  const hid_t f = H5Fcreate(foreign.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5Fclose(f);
  expect_error([&] { RunFile::scene_text(foreign); }, foreign, "not a cohdem run file");
}

// Overwrites element 0 of dataset `name` of state 0's file in place, as a damaged disk would.
template <class T>
void damage_state_dataset(const std::string& file, const std::string& name, T value, hid_t type) {
  const hid_t f = H5Fopen((file + ".states/00000.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  ASSERT_GE(d, 0);
  const hsize_t start = 0, count = 1;
  const hid_t fs = H5Dget_space(d), ms = H5Screate_simple(1, &count, nullptr);
  H5Sselect_hyperslab(fs, H5S_SELECT_SET, &start, nullptr, &count, nullptr);
  EXPECT_GE(H5Dwrite(d, type, ms, fs, H5P_DEFAULT, &value), 0);
  H5Sclose(ms);
  H5Sclose(fs);
  H5Dclose(d);
  H5Fclose(f);
}

// Loaded arrays are checked before use: a damaged value is reported, naming the dataset, the
// element and the state, never handed to a simulation, an analysis or a picture.
TEST_F(RunFileTest, DamagedStatesAreReportedNamingTheValue) {
  struct Case {
    const char* dataset;
    double real;
    int integer;
    const char* words;
  };
  const Case cases[] = {
      {"contacts/j", 0, 1000000, "contacts.j[0] = 1000000 is outside [0, 20)"},
      {"contacts/i", 0, -5, "contacts.i[0] = -5 is outside [0, 20)"},
      {"particles/mass", 0.0, 0, "particles.mass[0] = 0 is not positive"},
      {"particles/diameter", -1.0, 0, "particles.diameter[0] = -1 is not positive"},
      {"particles/sx", std::nan(""), 0, "particles.sx[0] = nan is not finite"},
      {"particles/sy", 1.5, 0, "particles.sy[0] = 1.5 is outside [0, 1)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.dataset);
    const std::string file = path(std::string("damaged_") + std::to_string(&c - cases) + ".h5");
    RunFile::create(file, kScene);
    RunFile::append(file, make_record(3, 20, 30), make_rows(3));
    if (std::string(c.dataset).rfind("contacts/", 0) == 0)
      damage_state_dataset(file, c.dataset, c.integer, H5T_NATIVE_INT);
    else
      damage_state_dataset(file, c.dataset, c.real, H5T_NATIVE_DOUBLE);
    // Any edit is caught by the seal first; sealed again, by the check of the value itself.
    expect_error([&] { RunFile::read_state(file, 0); }, file, "checksum does not match its seal");
    run_file_detail::seal_file(file + ".states/00000.h5");
    expect_error([&] { RunFile::read_state(file, 0); }, file, std::string("state 00000 is damaged: ") + c.words);
    EXPECT_EQ(RunFile::read_records(file).size(), 1u);  // the attributes are intact
  }
}

// A run file moved without its folder of states says which file is missing.
TEST_F(RunFileTest, MissingStateFileIsNamed) {
  const std::string file = path("run.h5");
  RunFile::create(file, kScene);
  RunFile::append(file, make_record(1, 20, 10), make_rows(1));
  // Renamed, it still finds its states: the links name the folder, which kept its name.
  const std::string renamed = path("renamed.h5");
  fs::rename(file, renamed);
  expect_same(RunFile::read_state(renamed, 0), make_record(1, 20, 10));
  fs::rename(renamed, file);
  fs::remove_all(file + ".states");
  expect_error([&] { RunFile::read_state(file, 0); }, file, "run.h5.states/00000.h5, which is missing");
  expect_error([&] { RunFile::read_timeseries(file); }, file, "which is missing");
}

// An append writes the new state's file and a small run file: the files of the earlier states
// are not touched, and the run file grows by a link per state, whatever the states' size.
TEST_F(RunFileTest, AppendWritesTheNewStateOnly) {
  const std::string file = path("run.h5");
  RunFile::create(file, kScene);
  std::vector<std::string> saved;  // each state file's bytes right after its append
  std::uintmax_t first_size = 0;
  for (int k = 0; k < 12; ++k) {
    RunFile::append(file, make_record(k, 2000, 3000), make_rows(k));
    saved.push_back(bytes_of(file + ".states/" + run_file_state_name(k) + ".h5"));
    if (k == 0) first_size = fs::file_size(file);
  }
  for (int k = 0; k < 12; ++k) EXPECT_EQ(bytes_of(file + ".states/" + run_file_state_name(k) + ".h5"), saved[k]) << k;
  EXPECT_LT(fs::file_size(file) - first_size, 11u * 1024u);  // under 1 KiB a state
  EXPECT_LT(fs::file_size(file), saved[0].size() / 10);
}

TEST_F(RunFileTest, TruncatedFileIsReportedClearly) {
  const std::string file = path("run.h5");
  RunFile::create(file, kScene);
  for (int k = 0; k < 2; ++k) RunFile::append(file, make_record(k, 300, 200), make_rows(k));
  const std::string bytes = bytes_of(file);
  for (double fraction : {0.5, 0.9, 0.999}) {
    SCOPED_TRACE(fraction);
    const std::string cut = path("cut.h5");
    write_bytes(cut, bytes.substr(0, std::size_t(fraction * double(bytes.size()))));
    expect_error([&] { RunFile::state_count(cut); }, cut, "truncated or corrupt: it holds");
    expect_error([&] { RunFile::read_state(cut, 0); }, cut, "bytes it was written with");
    expect_error([&] { RunFile::append(cut, make_record(5, 4, 1), {}); }, cut, "truncated or corrupt");
  }
  // Cut inside the superblock: no longer recognisable as HDF5 at all.
  const std::string tiny = path("tiny.h5");
  write_bytes(tiny, bytes.substr(0, 4));
  EXPECT_THROW(RunFile::state_count(tiny), std::runtime_error);
}

TEST_F(RunFileTest, InconsistentRecordIsRefusedAndFileUnchanged) {
  const std::string file = path("run.h5");
  RunFile::create(file, kScene);
  StateRecord bad = make_record(1, 10, 4);
  bad.state.particles.torque.pop_back();
  EXPECT_THROW(RunFile::append(file, bad, {}), std::invalid_argument);
  bad = make_record(1, 10, 4);
  bad.state.contacts.state.push_back(1);
  EXPECT_THROW(RunFile::append(file, bad, {}), std::invalid_argument);
  EXPECT_EQ(RunFile::state_count(file), 0);
}

// Nothing non-finite is ever saved: a NaN or an infinity anywhere in the state or its rows is
// refused, naming it, and the file is left as it was.
TEST_F(RunFileTest, NonFiniteStateIsRefusedAndFileUnchanged) {
  const std::string file = path("run.h5");
  RunFile::create(file, kScene);
  RunFile::append(file, make_record(1, 10, 4), make_rows(1));
  const std::string before = bytes_of(file);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto refused = [&](const StateRecord& r, const std::vector<TimeSeriesRow>& rows, const std::string& words) {
    try {
      RunFile::append(file, r, rows);
      ADD_FAILURE() << "accepted a state with " << words;
    } catch (const NumericalFailure& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("file unchanged"), std::string::npos) << e.what();
    }
    EXPECT_EQ(bytes_of(file), before);
    EXPECT_FALSE(fs::exists(file + ".tmp"));
  };
  StateRecord bad = make_record(2, 10, 4);
  bad.state.particles.vx[6] = nan;
  refused(bad, {}, "particles.vx[6] = nan is not finite");
  bad = make_record(2, 10, 4);
  bad.state.contacts.rolling_moment[3] = -inf;
  refused(bad, {}, "contacts.rolling_moment[3] = -inf");
  bad = make_record(2, 10, 4);
  bad.state.cell.length[1] = inf;
  refused(bad, {}, "cell_length[1] = inf");
  bad = make_record(2, 10, 4);
  bad.state.stress[1][0] = nan;
  refused(bad, {}, "stress[1][0] = nan");
  std::vector<TimeSeriesRow> rows = make_rows(2);
  rows[0].kinetic = nan;
  refused(make_record(2, 10, 4), rows, "timeseries.kinetic = nan");
  EXPECT_EQ(RunFile::state_count(file), 1);
}

TEST_F(RunFileTest, StaleTmpFromAnInterruptedAppendIsReplaced) {
  const std::string file = path("run.h5");
  RunFile::create(file, kScene);
  write_bytes(file + ".tmp", "half of an old append");
  RunFile::append(file, make_record(1, 20, 10), make_rows(1));
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  ASSERT_EQ(RunFile::state_count(file), 1);
  expect_same(RunFile::read_state(file, 0), make_record(1, 20, 10));
}

// The leftovers of an append cut short, replaced by a marker that the next append must
// overwrite or ignore: partly written files (*.tmp, of the run file or of a state) and state
// files that no link reaches yet (killed between the state's rename and the run file's).
int mark_leftovers(const std::string& file, int states, const std::string& marker) {
  int found = 0;
  std::vector<std::string> tmps;
  if (fs::exists(file + ".tmp")) tmps.push_back(file + ".tmp");
  const std::string folder = file + ".states";
  if (fs::exists(folder))
    for (const auto& entry : fs::directory_iterator(folder)) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() == ".tmp")
        tmps.push_back(entry.path().string());
      else if (std::stoi(name) >= states)
        ++found;  // an orphan state file
    }
  for (const std::string& tmp : tmps)
    if (bytes_of(tmp) != marker) {
      ++found;
      write_bytes(tmp, marker);
    }
  return found;
}

// A child appends large states forever, reporting each completed append through a pipe; the
// parent kills it with SIGKILL after a random delay. Every state reported (and possibly the one
// in flight, if its link was made) must be in the file and bitwise intact. Rounds go on until 20
// kills have hit an append in progress (leftovers found) and at least one append has completed
// (on a loaded machine an append and its fsyncs can take tens of milliseconds).
TEST_F(RunFileTest, SurvivesSigkillDuringAppend) {
  constexpr int kParticles = 3000, kContacts = 4000, kKillsDuringAppend = 20;
  const std::string kStale = "stale remains of a killed append";
  const std::string file = path("run.h5");
  RunFile::create(file, kScene);
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> delay_ms(2, 60);
  int committed = 0, mid_append = 0, rounds = 0;
  for (; rounds < 200 && (mid_append < kKillsDuringAppend || committed == 0); ++rounds) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const int first = committed;
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(fds[0]);
      for (int k = first;; ++k) {
        try {
          RunFile::append(file, make_record(k, kParticles, kContacts), make_rows(k));
        } catch (const std::exception& e) {
          std::fprintf(stderr, "child: %s\n", e.what());
          ::_exit(3);
        }
        const int done = k + 1;
        if (::write(fds[1], &done, sizeof done) != sizeof done) ::_exit(4);
      }
    }
    ::close(fds[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(rng)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << "the child ended by itself, exit status " << WEXITSTATUS(status);
    int done = 0;
    while (::read(fds[0], &done, sizeof done) == sizeof done) committed = done;
    ::close(fds[0]);

    const int n = RunFile::state_count(file);
    ASSERT_GE(n, committed);
    ASSERT_LE(n, committed + 1);  // the one in flight, if killed between its link and the report
    if (mark_leftovers(file, n, kStale) > 0) ++mid_append;
    committed = n;
    for (int k = first; k < n; ++k) {
      SCOPED_TRACE(k);
      expect_same(RunFile::read_state(file, k), make_record(k, kParticles, kContacts));
    }
    if (first > 0) expect_same(RunFile::read_state(file, 0), make_record(0, kParticles, kContacts));
    std::vector<TimeSeriesRow> rows;
    for (int k = 0; k < n; ++k) {
      const auto more = make_rows(k);
      rows.insert(rows.end(), more.begin(), more.end());
    }
    expect_rows(RunFile::read_timeseries(file), rows);
    if (HasFatalFailure()) return;
  }
  std::printf("[          ] %d rounds, %d states, %d kills during an append\n", rounds, committed, mid_append);
  EXPECT_GE(mid_append, kKillsDuringAppend);
  EXPECT_GT(committed, 0);
}

// Rewrites a format-4 run file into the layout of format 3: every state a group of the run file,
// one /timeseries for the run, format_version 3; the state files removed.
void make_format_three(const std::string& file) {
  const int n = RunFile::state_count(file);
  const std::vector<TimeSeriesRow> rows = RunFile::read_timeseries(file);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t states = H5Gopen2(f, "states", H5P_DEFAULT);
  for (int k = 0; k < n; ++k) {
    const std::string name = run_file_state_name(k);
    ASSERT_GE(H5Ldelete(states, name.c_str(), H5P_DEFAULT), 0);
    const hid_t source = H5Fopen((file + ".states/" + name + ".h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(source, 0);
    ASSERT_GE(H5Ocopy(source, "/", states, name.c_str(), H5P_DEFAULT, H5P_DEFAULT), 0);
    ASSERT_GE(H5Ldelete(states, (name + "/timeseries").c_str(), H5P_DEFAULT), 0);
    H5Fclose(source);
  }
  H5Gclose(states);
  const hid_t series = H5Gcreate2(f, "timeseries", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t count = rows.size();
  const hid_t space = H5Screate_simple(1, &count, nullptr);
  for (const auto& [field, member] : run_file_detail::kSeriesFields) {
    std::vector<double> column;
    for (const TimeSeriesRow& r : rows) column.push_back(r.*member);
    const hid_t d = H5Dcreate2(series, field, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (count > 0) H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, column.data());
    H5Dclose(d);
  }
  H5Sclose(space);
  H5Gclose(series);
  const int three = 3;
  const hid_t version = H5Aopen(f, "format_version", H5P_DEFAULT);
  H5Awrite(version, H5T_NATIVE_INT, &three);
  H5Aclose(version);
  H5Fclose(f);
  fs::remove_all(file + ".states");
  // Formats before 5 had no seal: the HDF5 file begins at byte 0.
  write_bytes(file, bytes_of(file).substr(run_file_detail::kSealBytes));
}

// Format 3 kept the states and the whole time series inside the run file: such files are still
// read, bitwise, and take results (moduli), but are never appended to.
TEST_F(RunFileTest, FormatThreeIsReadAndTakesResultsButIsNotExtended) {
  const std::string file = path("run.h5");
  RunFile::create(file, kScene);
  for (int k = 0; k < 3; ++k) RunFile::append(file, make_record(k, 30, 40), make_rows(k + 1));
  make_format_three(file);
  if (HasFatalFailure()) return;
  ASSERT_EQ(RunFile::state_count(file), 3);
  std::vector<TimeSeriesRow> rows;
  for (int k = 0; k < 3; ++k) {
    expect_same(RunFile::read_state(file, k), make_record(k, 30, 40));
    const auto more = make_rows(k + 1);
    rows.insert(rows.end(), more.begin(), more.end());
  }
  expect_rows(RunFile::read_timeseries(file), rows);
  ModuliResult m;
  m.stable = true;
  m.pairs = {0, 1};
  m.dfn = m.dft = m.dgamma = m.energy = {1.0, 2.0};
  RunFile::write_moduli(file, {{2, m}});
  EXPECT_EQ(RunFile::read_moduli(file, 2).pairs, m.pairs);
  EXPECT_FALSE(fs::exists(file + ".states"));  // stored in the run file, as format 3 does
  expect_error([&] { RunFile::append(file, make_record(3, 30, 40), {}); }, file, "never extended");
  EXPECT_EQ(RunFile::state_count(file), 3);
}

TEST_F(RunFileTest, ModuliRoundTripAndReplaceWithoutTouchingTheState) {
  const std::string file = path("run.h5");
  RunFile::create(file, kScene);
  RunFile::append(file, make_record(1, 20, 30), {});
  RunFile::append(file, make_record(2, 20, 30), {});
  EXPECT_FALSE(RunFile::has_moduli(file, 1));
  expect_error([&] { RunFile::read_moduli(file, 1); }, file, "no moduli");
  ModuliResult m;
  m.stable = true;
  m.elastic = false;
  m.threshold_pairs = {3, 7};
  m.bonds = 2;
  m.c11 = 1.5e4;
  m.c22 = 1.4e4;
  m.c12 = 3e3;
  m.bulk = 0.5 * (1.45e4 + 3e3);
  m.compliance[0][1] = m.compliance[1][0] = -2e-5;
  m.z2 = 3.25;
  m.pairs = {0, 4};
  m.dfn = {0.25, -0.5};
  m.dft = {1e-3, 2e-3};
  m.dgamma = {0.0, -1e-6};
  m.energy = {1.0, 2.0};
  m.failed_dof = "disk 3 rotation";
  m.factor_memory = 123456;
  RunFile::write_moduli(file, {{1, m}});
  m.c11 = 1.6e4;  // computed again: replaced
  RunFile::write_moduli(file, {{1, m}});
  ASSERT_TRUE(RunFile::has_moduli(file, 1));
  EXPECT_FALSE(RunFile::has_moduli(file, 0));
  const ModuliResult back = RunFile::read_moduli(file, 1);
  EXPECT_EQ(back.c11, 1.6e4);
  EXPECT_EQ(back.c12, m.c12);
  EXPECT_EQ(back.bulk, m.bulk);
  EXPECT_EQ(back.dft, m.dft);
  EXPECT_EQ(back.failed_dof, m.failed_dof);
  EXPECT_EQ(back.compliance[1][0], m.compliance[1][0]);
  EXPECT_EQ(back.z2, m.z2);
  EXPECT_TRUE(back.stable);
  EXPECT_FALSE(back.elastic);
  EXPECT_EQ(back.threshold_pairs, m.threshold_pairs);
  EXPECT_EQ(back.pairs, m.pairs);
  EXPECT_EQ(back.dfn, m.dfn);
  EXPECT_EQ(back.dgamma, m.dgamma);
  EXPECT_EQ(back.energy, m.energy);
  EXPECT_EQ(back.factor_memory, m.factor_memory);
  expect_same(RunFile::read_state(file, 1), make_record(2, 20, 30));
  // A bad index throws before anything is written.
  const std::string before = bytes_of(file);
  EXPECT_THROW(RunFile::write_moduli(file, {{0, m}, {2, m}}), std::out_of_range);
  EXPECT_EQ(bytes_of(file), before);
  EXPECT_FALSE(fs::exists(file + ".tmp"));
  // Appended together with its state, in the same rewrite.
  RunFile::append(file, make_record(3, 20, 30), {}, &m);
  ASSERT_TRUE(RunFile::has_moduli(file, 2));
  EXPECT_EQ(RunFile::read_moduli(file, 2).c11, m.c11);
  expect_same(RunFile::read_state(file, 2), make_record(3, 20, 30));
}

}  // namespace
}  // namespace cohdem
