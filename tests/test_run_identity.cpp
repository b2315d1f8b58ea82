// The seals and the identity of a run's files (format 5): a state file from another run, from
// another place of this run or with other arrays is refused by every reader, and by a resume before
// it writes anything; a special file never blocks a reader; a repair drops the states after a
// whole one; files of format 4 are still read, and never extended.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "host/io/file_seal.hpp"
#include "host/io/run_file.hpp"
#include "run_file_fixture.hpp"

namespace cohdem {
namespace {

using namespace run_file_test;
namespace fs = std::filesystem;

class RunIdentityTest : public RunFileTest {
 protected:
  // A run of `states` states, sample `sample` of kScene.
  std::string make_run(const std::string& name, const std::string& sample, int states) {
    const std::string file = path(name);
    RunFile::create(file, kScene, sample);
    for (int k = 0; k < states; ++k) RunFile::append(file, make_record(k, 30, 40), make_rows(k));
    return file;
  }
  static std::string state_path(const std::string& run, int k) { return run + ".states/" + run_file_state_name(k) + ".h5"; }
};

// Sets the double attribute `name` of a state file's root, sealing the file again: an edit that
// only the value checks or the checksums can catch.
void set_attribute(const std::string& file, const char* name, double value) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t a = H5Aopen(f, name, H5P_DEFAULT);
  ASSERT_GE(a, 0);
  EXPECT_GE(H5Awrite(a, H5T_NATIVE_DOUBLE, &value), 0);
  H5Aclose(a);
  H5Fclose(f);
  run_file_detail::seal_file(file);
}

// One value of a state's array changed, the file sealed again: its arrays no longer match their
// checksum, though every value is plausible.
void change_mass(const std::string& file) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "particles/mass", H5P_DEFAULT);
  ASSERT_GE(d, 0);
  std::vector<double> mass(30);
  ASSERT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, mass.data()), 0);
  mass[7] *= 2.0;
  EXPECT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, mass.data()), 0);
  H5Dclose(d);
  H5Fclose(f);
  run_file_detail::seal_file(file);
}

// Every reader and the resume's check refuse the state, naming it and what differs.
void expect_refused(const std::string& run, int k, const std::string& words) {
  expect_error([&] { RunFile::read_state(run, k); }, run, words);
  expect_error([&] { RunFile::read_timeseries(run); }, run, words);
  expect_error([&] { RunFile::check_before_append(run); }, run, words);
  expect_error([&] { RunFile::check_before_append(run); }, run, "nothing was written");
}

TEST_F(RunIdentityTest, EveryFileIsSealedAndEveryStateBoundToItsRun) {
  const std::string run = make_run("run.h5", "type1_s1", 2);
  for (const std::string& f : {run, state_path(run, 0), state_path(run, 1)}) {
    EXPECT_EQ(bytes_of(f).rfind("cohdem-seal 1\nsize ", 0), 0u) << f;
    EXPECT_EQ(run_file_detail::check_file(f, "file"), run_file_detail::Seal::sealed) << f;
  }
  EXPECT_EQ(RunFile::format_version_of(run), 5);
  RunFile::check_before_append(run);  // a whole run: nothing to say
  // Renamed with its folder, or copied elsewhere, a run is still whole: nothing in it names a path.
  fs::create_directory(path("moved"));
  fs::rename(run, path("moved/run.h5"));
  fs::rename(run + ".states", path("moved/run.h5.states"));
  RunFile::check_before_append(path("moved/run.h5"));
  expect_same(RunFile::read_state(path("moved/run.h5"), 1), make_record(1, 30, 40));
}

TEST_F(RunIdentityTest, AStateFileOfAnotherRunIsRefused) {
  const std::string run = make_run("a.h5", "type1_s1", 2);
  const std::string other = make_run("b.h5", "type1_s2", 2);
  fs::copy_file(state_path(other, 1), state_path(run, 1), fs::copy_options::overwrite_existing);
  expect_refused(run, 1, "state 00001 (" + state_path(run, 1) + ") belongs to another run");
  expect_refused(run, 1, "\"sample type1_s2\", the run \"sample type1_s1\" (the same scene)");
  EXPECT_NO_THROW(RunFile::read_state(run, 0));  // the others are read as before
  // The way out: drop it and the states after it, and append again.
  expect_error([&] { RunFile::check_before_append(run); }, run, "cohdem repair " + run + " --truncate-after 0");
  EXPECT_EQ(RunFile::truncate_after(run, 0), 1);
  EXPECT_FALSE(fs::exists(state_path(run, 1)));
  RunFile::check_before_append(run);
  RunFile::append(run, make_record(1, 30, 40), make_rows(1));
  expect_same(RunFile::read_state(run, 1), make_record(1, 30, 40));
}

TEST_F(RunIdentityTest, StatesInEachOthersPlaceAreRefused) {
  const std::string run = make_run("run.h5", "type1_s1", 3);
  fs::rename(state_path(run, 1), path("x.h5"));
  fs::rename(state_path(run, 2), state_path(run, 1));
  fs::rename(path("x.h5"), state_path(run, 2));
  expect_refused(run, 1, "is state 00002 of this run (its index), in the place of state 00001");
  expect_error([&] { RunFile::read_state(run, 2); }, run, "is state 00001 of this run");
  EXPECT_NO_THROW(RunFile::read_state(run, 0));
}

TEST_F(RunIdentityTest, OtherArraysOrAnotherChecksumAreRefused) {
  const std::string run = make_run("run.h5", "type1_s1", 3);
  // Plausible values, sealed again: the checksum of the arrays tells.
  change_mass(state_path(run, 1));
  expect_refused(run, 1, "its arrays differ from those it was saved with");
  // A checksum that is not the run's (a state file of the same run saved again elsewhere, or
  // forged): the run file's table tells.
  const hid_t f = H5Fopen(state_path(run, 2).c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  ASSERT_GE(H5Adelete(f, "checksum"), 0);
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  const hid_t s = H5Screate(H5S_SCALAR), a = H5Acreate2(f, "checksum", t, s, H5P_DEFAULT, H5P_DEFAULT);
  const char* forged = "0000000000000000000000000000000000000000000000000000000000000000";
  H5Awrite(a, t, &forged);
  H5Aclose(a), H5Sclose(s), H5Tclose(t), H5Fclose(f);
  run_file_detail::seal_file(state_path(run, 2));
  expect_error([&] { RunFile::read_state(run, 2); }, run, "holds other arrays than the run saved as state 00002");
  // An attribute changed and sealed again: the value checks behind the seal still hold.
  set_attribute(state_path(run, 0), "time", -std::numeric_limits<double>::infinity());
  expect_refused(run, 0, "time = -inf is not finite");
  expect_error([&] { RunFile::read_records(run); }, run, "time = -inf is not finite");
  expect_error([&] { RunFile::check_before_append(run); }, run, "it is the run's first state");
}

TEST_F(RunIdentityTest, DamagedBytesAreRefusedBeforeHdf5ReadsThem) {
  const std::string run = make_run("run.h5", "type1_s1", 2);
  std::string bytes = bytes_of(state_path(run, 1));
  bytes[bytes.size() / 2] ^= 0x10;
  write_bytes(state_path(run, 1), bytes);
  expect_refused(run, 1, "damaged: its bytes differ from those it was written with");
  bytes = bytes_of(run);
  bytes[60] ^= 0x01;  // in the seal itself: its digest
  write_bytes(run, bytes);
  expect_error([&] { RunFile::state_count(run); }, run, "damaged");
  expect_error([&] { RunFile::check_before_append(run); }, run, "start the run again");
}

TEST_F(RunIdentityTest, LinksOutsideTheRunsFolderAreRefused) {
  const std::string run = make_run("run.h5", "type1_s1", 2);
  const std::string other = make_run("other.h5", "type1_s2", 2);
  for (const std::string& target : {state_path(other, 1), std::string("../x/run.h5.states/00001.h5")}) {
    SCOPED_TRACE(target);
    const std::string copy = path("linked.h5");
    fs::remove(copy);
    fs::remove_all(copy + ".states");
    fs::copy_file(run, copy);
    fs::copy(run + ".states", copy + ".states");
    const hid_t f = H5Fopen(copy.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "states/00001", H5P_DEFAULT), 0);
    ASSERT_GE(H5Lcreate_external(target.c_str(), "/", f, "states/00001", H5P_DEFAULT, H5P_DEFAULT), 0);
    H5Fclose(f);
    run_file_detail::seal_file(copy);
    expect_refused(copy, 1, "state 00001 links to " + target + ", outside the run's own folder");
  }
  // A folder of states that is a link: a resume would write into another run's folder.
  fs::remove_all(run + ".states");
  fs::create_directory_symlink(fs::path(other + ".states").filename(), run + ".states");
  expect_error([&] { RunFile::read_state(run, 1); }, run, "belongs to another run");
  expect_error([&] { RunFile::check_before_append(run); }, run, "is a symbolic link");
  expect_error([&] { RunFile::append(run, make_record(2, 30, 40), {}); }, run, "is a symbolic link");
  EXPECT_EQ(RunFile::state_count(other), 2);
  EXPECT_FALSE(fs::exists(other + ".states/00002.h5"));
}

// A link removed by hand (the run file sealed again) leaves the table a row too many: the run file
// no longer says what its states are, and is refused, not read as a shorter run.
TEST_F(RunIdentityTest, ATableOfAnotherLengthThanTheStatesIsRefused) {
  const std::string run = make_run("run.h5", "type1_s1", 2);
  const hid_t f = H5Fopen(run.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  ASSERT_GE(H5Ldelete(f, "states/00001", H5P_DEFAULT), 0);
  H5Fclose(f);
  run_file_detail::seal_file(run);
  expect_error([&] { RunFile::read_state(run, 0); }, run, "its table of checksums has 2 rows for 1 states");
  expect_error([&] { RunFile::check_before_append(run); }, run, "start the run again");
  expect_error([&] { RunFile::append(run, make_record(1, 30, 40), {}); }, run, "2 rows for 1 states");
}

// A FIFO or a folder in a file's place is refused at once: a reader that opened a FIFO for
// reading would wait for a writer forever.
TEST_F(RunIdentityTest, SpecialFilesAreRefusedWithoutBlocking) {
  const std::string run = make_run("run.h5", "type1_s1", 2);
  fs::remove(state_path(run, 1));
  ASSERT_EQ(::mkfifo(state_path(run, 1).c_str(), 0644), 0);
  const auto start = std::chrono::steady_clock::now();
  expect_refused(run, 1, "is a FIFO (named pipe), not a regular file");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  fs::remove(state_path(run, 1));
  fs::create_directory(state_path(run, 1));
  expect_refused(run, 1, "is a folder, not a regular file");
  // A stale temporary of another kind than ours: named, left, nothing written; a regular one is
  // ours, and replaced.
  const std::string fresh = make_run("fresh.h5", "type1_s1", 1);
  ASSERT_EQ(::mkfifo((fresh + ".tmp").c_str(), 0644), 0);
  expect_error([&] { RunFile::check_before_append(fresh); }, fresh + ".tmp", "none of cohdem's");
  expect_error([&] { RunFile::append(fresh, make_record(1, 30, 40), make_rows(1)); }, fresh + ".tmp", "none of cohdem's");
  EXPECT_TRUE(fs::is_fifo(fresh + ".tmp"));
  EXPECT_EQ(RunFile::state_count(fresh), 1);
  EXPECT_FALSE(fs::exists(state_path(fresh, 1)));
  fs::remove(fresh + ".tmp");
  ASSERT_EQ(::mkfifo((state_path(fresh, 1) + ".tmp").c_str(), 0644), 0);
  expect_error([&] { RunFile::check_before_append(fresh); }, state_path(fresh, 1) + ".tmp", "none of cohdem's");
  expect_error([&] { RunFile::append(fresh, make_record(1, 30, 40), make_rows(1)); }, state_path(fresh, 1) + ".tmp",
               "none of cohdem's");
  EXPECT_EQ(RunFile::state_count(fresh), 1);
}

TEST_F(RunIdentityTest, RepairKeepsTheWholeStatesAndRefusesToKeepADamagedOne) {
  const std::string run = make_run("run.h5", "type1_s1", 4);
  change_mass(state_path(run, 1));
  const std::string before = bytes_of(run);
  expect_error([&] { RunFile::truncate_after(run, 2); }, run, "keep fewer (--truncate-after 0)");
  EXPECT_EQ(bytes_of(run), before);  // nothing written
  EXPECT_TRUE(fs::exists(state_path(run, 3)));
  EXPECT_EQ(RunFile::truncate_after(run, 0), 3);
  EXPECT_EQ(RunFile::state_count(run), 1);
  for (int k = 1; k < 4; ++k) EXPECT_FALSE(fs::exists(state_path(run, k))) << k;
  EXPECT_EQ(RunFile::truncate_after(run, 5), 0);  // nothing after state 5 to drop
  EXPECT_THROW(RunFile::truncate_after(run, -1), std::out_of_range);
  RunFile::check_before_append(run);
  for (int k = 1; k < 4; ++k) RunFile::append(run, make_record(k, 30, 40), make_rows(k));
  for (int k = 0; k < 4; ++k) expect_same(RunFile::read_state(run, k), make_record(k, 30, 40));
}

// A file of format 4 (no seal, no identity) is read, its values checked as before, and never
// extended: a resume could not check it.
TEST_F(RunIdentityTest, FormatFourIsReadButNotExtended) {
  const std::string run = make_run("run.h5", "type1_s1", 2);
  for (const std::string& f : {run, state_path(run, 0), state_path(run, 1)}) {
    const hid_t h = H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(h, 0);
    for (const char* name : {"identity", "index", "checksum"})
      if (H5Aexists(h, name) > 0) H5Adelete(h, name);
    if (f == run) {
      const int four = 4;
      const hid_t a = H5Aopen(h, "format_version", H5P_DEFAULT);
      H5Awrite(a, H5T_NATIVE_INT, &four);
      H5Aclose(a);
      H5Ldelete(h, "state_checksums", H5P_DEFAULT);
    }
    H5Fclose(h);
    write_bytes(f, bytes_of(f).substr(run_file_detail::kSealBytes));
  }
  EXPECT_EQ(RunFile::format_version_of(run), 4);
  for (int k = 0; k < 2; ++k) expect_same(RunFile::read_state(run, k), make_record(k, 30, 40));
  expect_error([&] { RunFile::check_before_append(run); }, run, "is read, never extended");
  expect_error([&] { RunFile::append(run, make_record(2, 30, 40), {}); }, run, "is read, never extended");
  // A format-5 run file that lost its seal is damaged, not old.
  const std::string sealed = make_run("sealed.h5", "type1_s1", 1);
  write_bytes(sealed, bytes_of(sealed).substr(run_file_detail::kSealBytes));
  expect_error([&] { RunFile::state_count(sealed); }, sealed, "begins with its seal, and this one has none");
}

}  // namespace
}  // namespace cohdem
