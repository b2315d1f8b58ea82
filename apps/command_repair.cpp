// `cohdem repair RUN.h5 --truncate-after K`: keeps states 0..K of a run file and drops the rest,
// so that a run whose later states are damaged or foreign resumes from its last whole state (the
// same command then runs the dropped states again, to the same bits).
#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "host/io/run_file.hpp"
#include "output_lock.hpp"

namespace cohdem::app {
namespace {

struct RepairOptions {
  std::string file;
  int truncate_after = -1;
};

int repair_command(const RepairOptions& o) {
  // One writer per output folder: a run appending to this file meanwhile is waited for by no one.
  OutputLock lock;
  const std::filesystem::path folder = std::filesystem::path(o.file).parent_path();
  if (const std::string held = lock.acquire(folder.empty() ? "." : folder.string()); !held.empty()) {
    fmt::print(stderr, "cohdem: repair: {}\n", held);
    return kExitBadInput;
  }
  const int count = RunFile::state_count(o.file);
  const int dropped = RunFile::truncate_after(o.file, o.truncate_after);
  if (dropped == 0)
    fmt::print("{}: {} states, none after state {}: nothing to drop\n", o.file, count, o.truncate_after);
  else
    fmt::print("{}: kept states 0 to {}, dropped {} state(s) ({} to {}) and any analysis of the run; the same `cohdem run` "
               "resumes from state {}\n",
               o.file, o.truncate_after, dropped, o.truncate_after + 1, count - 1, o.truncate_after);
  return kExitSuccess;
}

}  // namespace

Subcommand add_repair_command(CLI::App& app) {
  auto o = std::make_shared<RepairOptions>();
  CLI::App* cmd = app.add_subcommand("repair", "drop the states of a run file after a whole one, to resume from it");
  cmd->add_option("file", o->file, "run file (HDF5)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--truncate-after", o->truncate_after, "keep states 0 to K (each checked first), drop the others")
      ->required()
      ->check(whole_index());
  return {cmd, [o] { return repair_command(*o); }};
}

}  // namespace cohdem::app
