// What a resume checks before it extends a run, and the repair that drops the states from a
// damaged one on, so that the run can be resumed from the whole states before it.
#include <sys/stat.h>
#include <unistd.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "host/io/file_seal.hpp"
#include "host/io/run_file.hpp"
#include "host/io/run_file_hdf5.hpp"
#include "host/io/safe_replace.hpp"

namespace cohdem {

using namespace run_file_detail;

namespace {

// The run file and its states as a resume or a repair needs them: format 5, its count of states
// and table of checksums in agreement.
int checked_count(const std::string& path, const std::string& what) {
  const Io io{path};
  Handle file = open_run(io, H5F_ACC_RDONLY);
  const int version = format_of(io, file);
  if (version < kFirstSealedFormat)
    unreadable(path, "format_version " + std::to_string(version) + " is read, never " + what +
                         " (its files carry no checksums to check them by; this build " + what + " format " +
                         std::to_string(RunFile::format_version) + "; run the scene again into a new directory)");
  read_identity(io, file);  // its table: a row per state
  return count_states(io, file);
}

}  // namespace

void RunFile::check_before_append(const std::string& path) {
  const std::string start_again = "; the way out is to start the run again: move " + path + " and " +
                                  states_folder(path) + " away, then run the same command; nothing was written";
  int count = 0;
  try {
    count = checked_count(path, "extended");
  } catch (const DamagedRunFile& e) {
    throw DamagedRunFile(e.what() + start_again);
  }
  struct stat st;
  const std::string folder = states_folder(path);
  if (::lstat(folder.c_str(), &st) == 0 && S_ISLNK(st.st_mode))
    unreadable(path, "its folder of states " + folder +
                         " is a symbolic link: a resume would write this run's states into the folder it points to; "
                         "replace the link by a copy of that folder, or start again; nothing was written");
  for (int k = 0; k < count; ++k) {
    try {
      read_state(path, k);
    } catch (const DamagedRunFile& e) {
      const std::string name = state_name(k);
      if (k == 0) throw DamagedRunFile(e.what() + std::string("; it is the run's first state") + start_again);
      throw DamagedRunFile(e.what() + std::string("; states 00000 to ") + state_name(k - 1) +
                           " are whole: `cohdem repair " + path + " --truncate-after " + std::to_string(k - 1) +
                           "` keeps them and drops state " + name +
                           " and those after it, and the same command then runs them again; nothing was written");
    }
  }
  // What an append writes through: a file of another kind than ours stops it, named now.
  for (const std::string& place : {path + ".tmp", state_file(path, count) + ".tmp"})
    if (const std::string problem = foreign_temporary(place); !problem.empty())
      throw DamagedRunFile(problem + "; nothing was written");
}

int RunFile::truncate_after(const std::string& path, int last) {
  if (last < 0)
    throw std::out_of_range(path + ": --truncate-after " + std::to_string(last) +
                            " keeps no state (valid: 0 and up; to drop every state, start the run again)");
  const int count = checked_count(path, "repaired");
  // The states kept are checked even when none is dropped: a repair leaves a run that resumes.
  for (int k = 0; k <= last && k < count; ++k) {
    try {
      read_state(path, k);
    } catch (const DamagedRunFile& e) {
      throw DamagedRunFile(e.what() + std::string("; the states kept must be whole") +
                           (k > 0 ? ": keep fewer (--truncate-after " + std::to_string(k - 1) + ")"
                                  : ": this is the run's first state, so start the run again") +
                           "; nothing was written");
    }
  }
  if (last >= count - 1) return 0;
  // The run file first: once it no longer links them, the dropped files are orphans that no reader
  // sees and the next append replaces, whether or not their removal below completes.
  try {
    edit_copy_and_rename(path, [&](const std::string& tmp) {
      const Io io{tmp};
      Handle file = open_run(io, H5F_ACC_RDWR);
      {
        Handle states = open_group(io, file, "states");
        for (int k = count - 1; k > last; --k)
          io.check(H5Ldelete(states, state_name(k).c_str(), H5P_DEFAULT), "unlinking state " + state_name(k));
      }
      shorten_checksum_table(io, file, last + 1);
      if (H5Lexists(file, "analysis", H5P_DEFAULT) > 0)
        io.check(H5Ldelete(file, "analysis", H5P_DEFAULT), "removing the run's analysis");
      io.check(file.close(), "closing");
      seal_file(tmp);
    });
  } catch (const InputFileError&) {
    throw;
  } catch (const std::exception& e) {
    unwritable(path, std::string("repair failed, file unchanged: ") + e.what());
  }
  std::vector<std::string> left;
  for (int k = last + 1; k < count; ++k)
    for (const std::string& file : {state_file(path, k), state_file(path, k) + ".tmp"}) {
      struct stat st;
      if (::lstat(file.c_str(), &st) != 0) continue;
      if (S_ISDIR(st.st_mode) || ::unlink(file.c_str()) != 0) left.push_back(file);
    }
  fsync_path(directory_of(state_file(path, 0)), true);
  if (!left.empty()) {
    std::string names;
    for (const std::string& f : left) names += (names.empty() ? "" : ", ") + f;
    throw OutputError(path + ": states " + state_name(last + 1) + " on are dropped from the run file, but " + names +
                      " could not be removed (no reader sees them; the next append replaces a file there)");
  }
  return count - 1 - last;
}

}  // namespace cohdem
