#pragma once
// The run file: one HDF5 file per run holding the scene text, every saved state (restartable
// and analysable) and the time series of the cell and energy. Layout: docs/FILE_FORMAT.md.
//
// Format 4 keeps each state in a file of its own (PATH.states/NNNNN.h5), linked from the run
// file, so that an append writes the new state and a small run file, whatever the states before.
//
// Single writer: one process appends to a given file at a time. Readers never see a partly
// written file, because every file is written aside and renamed over the original.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "host/io/file_errors.hpp"
#include "host/state/moduli_result.hpp"
#include "host/state/state_record.hpp"

namespace cohdem {

// A file that cannot be read as a run file: missing, not a cohdem run file, of a format this build
// does not read (or, to store into it, does not write), truncated, corrupt, or holding a damaged
// state. The message names the path and the problem (the dataset and element, for a damaged value).
class DamagedRunFile : public InputFileError {
 public:
  using InputFileError::InputFileError;
};

// Every function throws DamagedRunFile when the file cannot be read, and OutputError
// (file_errors.hpp) naming the path and the problem when it cannot be written.
class RunFile {
 public:
  // Format 4: each state, with the time-series rows of its stage, in a state file of its own.
  // Formats 2 to 4 are read and their results stored; only format 5 is appended to.
  // Format 3: contacts/normal_force is the static normal force (format 2 stored the total, with
  // the normal dashpot) and states carry their EquilibriumMeasures. Formats 2 and 3 are read;
  // results (moduli, analysis) are still stored into format 3.
  // Format 5: every file sealed (its length and checksum in its first 512 bytes, file_seal.hpp),
  // and each state file bound to its run: the run's identity, its index, the checksum of its
  // arrays, which the run file's table holds too.
  static constexpr int format_version = 5;
  static constexpr int oldest_readable_version = 2;

  // Creates a new run file holding the scene text and no state, its identity made of the scene's
  // digest and `sample` (its type and seed, "type1_s1"). Never overwrites: throws if the path exists.
  static void create(const std::string& path, const std::string& scene_text, const std::string& sample = "");

  // Appends one state and the time-series rows since the previous append. Crash-safe: writes the
  // state's file aside, fsyncs it and renames it into place, then links it into a copy of the run
  // file renamed over the original, so a crash at any moment leaves every state already saved
  // intact, and the new one either linked whole or not at all. Throws
  // NumericalFailure (finite_watchdog.hpp; file untouched) when the state or a row holds a NaN
  // or an infinity, and std::invalid_argument (file untouched) when the state is one a reader
  // would call damaged (state_checks.hpp: unequal array lengths, an index out of range, ...).
  // `moduli`, when given, is stored with the state in the same rewrite.
  static void append(const std::string& path, const StateRecord& record, const std::vector<TimeSeriesRow>& rows,
                     const ModuliResult* moduli = nullptr);

  // Whether anything is at `path` (a file of any kind, a dangling or looping link): where there
  // is, a reader names its problem; never throws.
  static bool present(const std::string& path);

  static int state_count(const std::string& path);
  static int format_version_of(const std::string& path);

  // What a resume checks before it appends anything: every state as read_state checks it (its
  // file's seal, its identity, index and checksum, its values), the links inside the run's own
  // folder, the folder of states no symbolic link, no temporary of another kind than ours in the
  // way, and the format one this build extends. Throws DamagedRunFile naming the first problem
  // and the way out: `cohdem repair PATH --truncate-after K` when the states before it are whole,
  // else starting again.
  static void check_before_append(const std::string& path);

  // Keeps states 0..last and drops the others: their links and checksums (in one rewrite of the
  // run file), then their files, and the run's /analysis, which they took part in. States
  // 0..last are checked first (nothing is written when one is damaged). Returns the number of
  // states dropped; throws std::out_of_range when `last` is below -1.
  static int truncate_after(const std::string& path, int last);
  // Throws std::out_of_range, with the valid range in the message, on a bad index, and
  // DamagedRunFile naming the first problem of a damaged state (state_checks.hpp).
  static StateRecord read_state(const std::string& path, int index);
  // Every state's record without its particle and contact arrays (labels, flags, summaries,
  // cell, stress): cheap, for tables.
  static std::vector<StateRecord> read_records(const std::string& path);
  static std::vector<TimeSeriesRow> read_timeseries(const std::string& path);
  static std::string scene_text(const std::string& path);

  // The moduli of the given states, each stored in its state's group (replacing earlier ones),
  // each state's file rewritten crash-safely (run_file_hdf5.hpp, edit_run). Throws
  // std::out_of_range on a bad index, nothing written.
  static void write_moduli(const std::string& path, const std::vector<std::pair<int, ModuliResult>>& moduli);
  static bool has_moduli(const std::string& path, int index);
  // Throws InputFileError when the state has none.
  static ModuliResult read_moduli(const std::string& path, int index);
};

}  // namespace cohdem
