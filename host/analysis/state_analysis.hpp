#pragma once
// Measurements of one equilibrium state (MODEL.md section 7, structure and forces): coordination
// split by the sign of the normal force, distant pairs, x22, rattlers, force distributions, the
// mean force against its prediction, the contact changes from the previous state, and the fabric.
#include <vector>

#include "host/analysis/density_field.hpp"
#include "host/state/fabric.hpp"
#include "host/state/state_record.hpp"
#include "host/state/system_state.hpp"

namespace cohdem {

struct Histogram {
  std::vector<double> edges, density;  // edges: bins + 1; density integrates to 1
};

// Equal bins over [min, max] of the values (one bin around a single value).
Histogram histogram(const std::vector<double>& values, int bins);

struct ContactChanges {
  int maintained = -1, destroyed = -1, created = -1;  // -1: no previous state
};

// Contacts (h < 0) of `before` kept, lost and new in `after`; both lists sorted by (i, j).
ContactChanges contact_changes(const ContactSnapshot& before, const ContactSnapshot& after);

struct StateAnalysis {
  double pressure_reduced = 0;                // P* (or P / K_N without adhesion)
  StateSummary summary;                       // Phi, z, z+, z-, z0, distant pairs (loading_program.hpp)
  double x22 = 0;                             // fraction of contacts between two disks of coordination 2
  int rattlers = 0;                           // cohesionless states only (else 0)
  double x0 = 0, z_star = 0;                  // rattler fraction, backbone coordination z / (1 - x0)
  double mean_fn = 0, mean_fn_predicted = 0;  // <F_N> over interacting pairs; 7 pi a P / (9 z Phi)
  Histogram fn;                               // F_N in units of F0 (P a without adhesion)
  Histogram fn_over_p;                        // F_N / (P a), i.e. F_N / P* in units of F0
  ContactChanges changes;
  DensityCorrelation density;
  Fabric fabric;        // contact orientations and force anisotropies (host/state/fabric.hpp)
  double q_over_p = 0;  // the deviatoric stress ratio of the state's stress, sqrt((s11 - s22)^2 / 4 + s12^2) / p
};

struct AnalysisSettings {
  double zero_force = 0;     // |F_N| at or below it counts as zero
  double f0 = 1, d_max = 1;  // adhesion force (0: cohesionless) and largest diameter
  double pressure_reduced = 0;
  int histogram_bins = 40;
  MeshSettings mesh;
};

StateAnalysis analyze_state(const SystemState& state, const SystemState* previous, const AnalysisSettings& settings);

}  // namespace cohdem
