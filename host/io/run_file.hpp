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
  // Format 3: contacts/normal_force is the static normal force (format 2 stored the total, with
  // the normal dashpot) and states carry their EquilibriumMeasures. Formats 2 and 3 are read;
  // results (moduli, analysis) are still stored into format 3.
  static constexpr int format_version = 4;
  static constexpr int oldest_readable_version = 2;

  // Creates a new run file holding the scene text and no state. Never overwrites: throws if
  // the path exists.
  static void create(const std::string& path, const std::string& scene_text);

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

  static int state_count(const std::string& path);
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
