#pragma once
// The run file: one HDF5 file per run holding the scene text, every saved state (restartable
// and analysable) and the time series of the cell and energy. Layout: docs/FILE_FORMAT.md.
//
// Single writer: one process appends to a given file at a time. Readers never see a partly
// written file, because every write goes to a copy that is renamed over the original.
#include <string>
#include <utility>
#include <vector>

#include "host/state/moduli_result.hpp"
#include "host/state/state_record.hpp"

namespace cohdem {

// Every function throws std::runtime_error naming the path and the problem when the file is
// missing, not a cohdem run file, truncated or corrupt, or cannot be written.
class RunFile {
 public:
  // Format 3: contacts/normal_force is the static normal force (format 2 stored the total, with
  // the normal dashpot) and states carry their EquilibriumMeasures. Format 2 files are read.
  static constexpr int format_version = 3;
  static constexpr int oldest_readable_version = 2;

  // Creates a new run file holding the scene text and no state. Never overwrites: throws if
  // the path exists.
  static void create(const std::string& path, const std::string& scene_text);

  // Appends one state and the time-series rows since the previous append. Crash-safe: writes a
  // copy (path + ".tmp"), fsyncs it, renames it over the original, so a crash at any moment
  // leaves the previous file and every state already saved intact. Throws
  // std::invalid_argument (file untouched) when the record's arrays have unequal lengths, and
  // NumericalFailure (finite_watchdog.hpp; file untouched) when the state or a row holds a NaN
  // or an infinity: nothing non-finite is ever saved.
  // `moduli`, when given, is stored with the state in the same rewrite.
  static void append(const std::string& path, const StateRecord& record, const std::vector<TimeSeriesRow>& rows,
                     const ModuliResult* moduli = nullptr);

  static int state_count(const std::string& path);
  // Throws std::out_of_range, with the valid range in the message, on a bad index.
  static StateRecord read_state(const std::string& path, int index);
  // Every state's record without its particle and contact arrays (labels, flags, summaries,
  // cell, stress): cheap, for tables.
  static std::vector<StateRecord> read_records(const std::string& path);
  static std::vector<TimeSeriesRow> read_timeseries(const std::string& path);
  static std::string scene_text(const std::string& path);

  // The moduli of the given states, each stored in its state's group (replacing earlier ones),
  // in one crash-safe rewrite like append. Throws std::out_of_range on a bad index, file untouched.
  static void write_moduli(const std::string& path, const std::vector<std::pair<int, ModuliResult>>& moduli);
  static bool has_moduli(const std::string& path, int index);
  // Throws std::runtime_error when the state has none.
  static ModuliResult read_moduli(const std::string& path, int index);
};

}  // namespace cohdem
