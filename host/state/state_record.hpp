#pragma once
// What a saved state carries beside its arrays, and the time series of a run: the records that
// the dynamics produce, the run file stores and the analyses read.
#include <cmath>
#include <string>

#include "host/state/system_state.hpp"

namespace cohdem {

// One sample of the run's time series (absolute units, as the engine computes them).
struct TimeSeriesRow {
  double time = 0, L1 = 0, L2 = 0, sigma1 = 0, sigma2 = 0, kinetic = 0, max_force = 0, max_moment = 0, z = 0;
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
// no attributes in the file, when not measured, as in files of format 2). Forces and moments are the largest over the
// disks, in absolute units: the static net force and moment (criteria 1-2), the stress error of the static forces
// (criterion 3), the kinetic energy per grain (criterion 4), and the net dashpot force and moment, which the criteria
// leave out.
struct EquilibriumMeasures {
  double max_force = NAN, max_moment = NAN, stress_error = NAN, kinetic_per_grain = NAN;
  double max_dashpot_force = NAN, max_dashpot_moment = NAN;
};

// The part of a sample's plan a state belongs to (MODEL.md section 6), and of a stress path after
// it (docs/SCENES.md, "[path]"): loading along it, its unloading and reloading cycles, the
// directions of a yield-surface probe.
enum class Branch { preparation, compression, unload, reload, decompression, path, path_unload, path_reload, probe };
const char* branch_name(Branch b);  // "preparation", "compression", ...
// The branch of a saved state, from the first word of its label ("compression P*=0.01"): the
// run file stores labels only. Branch::preparation for any other label.
Branch branch_of_label(const std::string& label);

// Where a state of a [path] lies on it (docs/SCENES.md, "[path]"): its value x and a probe's
// direction theta (degrees), the path's p0, the stresses imposed on the components flagged, the
// strain of the cell over its relaxation, and whether it failed: no equilibrium before that
// strain passed path.failure_strain or the budget was spent (its path ends there).
struct PathPoint {
  bool on_path = false;
  double x = 0, theta = 0, p0 = 0;
  double imposed[3] = {0, 0, 0};  // sigma_11, sigma_22, sigma_12
  bool stress_controlled[3] = {false, false, false};
  double strain = 0;
  bool failed = false;
};

struct StateRecord {
  SystemState state;
  std::string label;          // e.g. "compression P*=0.01"
  int stage = -1;             // index of the stage of the sample's plan that ended here
  bool equilibrated = false;  // the stage reached its goal (for relaxations: all criteria held)
  EquilibriumFlags criteria;  // which held (relaxations only)
  EquilibriumMeasures measures;
  double wall_seconds = 0;  // wall time spent in the stage
  double stage_time = 0;    // simulated time spent in the stage
  StateSummary summary;
  Branch branch = Branch::preparation;  // the label's first word (branch_of_label)
  PathPoint path;                       // on_path false outside a [path]
};

}  // namespace cohdem
