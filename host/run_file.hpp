#pragma once
// The run file: one HDF5 file per run holding the scene text, every saved state (restartable
// and analysable) and the time series of the cell and energy. Layout: docs/FILE_FORMAT.md.
//
// Single writer: one process appends to a given file at a time. Readers never see a partly
// written file, because every write goes to a copy that is renamed over the original.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "host/moduli_result.hpp"
#include "host/system_state.hpp"

namespace cohdem {

// One sample of the run's time series (absolute units, as the engine computes them).
struct TimeSeriesRow {
  double time = 0, L1 = 0, L2 = 0, sigma1 = 0, sigma2 = 0, kinetic = 0, max_force = 0,
         max_moment = 0, z = 0;
};

// Which of the equilibrium criteria of MODEL.md section 5 held.
struct EquilibriumFlags {
  bool force = false, moment = false, stress = false, kinetic = false;
  bool all() const { return force && moment && stress && kinetic; }
};

// Structure of a state (MODEL.md section 7): solid fraction and coordination numbers, z split by
// the sign of the normal force, zero within a tolerance.
struct StateSummary {
  double phi = 0, z = 0, z_plus = 0, z_minus = 0, z_zero = 0;
  int distant = 0;  // distant attractive pairs, 0 < h < D0
};

// What the equilibrium criterion measured when the stage ended (relaxations only; NaN here, and
// no attributes in the file, when not measured, as in files of format 2). Forces and moments are the largest over the disks, in
// absolute units: the static net force and moment (criteria 1-2), the stress error of the static
// forces (criterion 3), the kinetic energy per grain (criterion 4), and the net dashpot force and
// moment, which the criteria leave out.
struct EquilibriumMeasures {
  double max_force = NAN, max_moment = NAN, stress_error = NAN, kinetic_per_grain = NAN;
  double max_dashpot_force = NAN, max_dashpot_moment = NAN;
};

struct StateRecord {
  SystemState state;
  std::string label;          // e.g. "compression P*=0.01"
  int stage = -1;             // index of the stage of the sample's plan that ended here
  bool equilibrated = false;  // the stage reached its goal (for relaxations: all criteria held)
  EquilibriumFlags criteria;  // which held (relaxations only)
  EquilibriumMeasures measures;
  double wall_seconds = 0;    // wall time spent in the stage
  double stage_time = 0;      // simulated time spent in the stage
  StateSummary summary;
};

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
  static void append(const std::string& path, const StateRecord& record,
                     const std::vector<TimeSeriesRow>& rows, const ModuliResult* moduli = nullptr);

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
