#pragma once
// The analysis of a whole run file: every equilibrium state measured (state_analysis.hpp), the
// consolidation curve of its compression branch fitted, both stored back into the file.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "host/analysis/analysis_file.hpp"
#include "host/analysis/failure_points.hpp"
#include "host/scene/scene.hpp"

namespace cohdem {

struct RunAnalysis {
  std::vector<std::pair<int, StateAnalysis>> states;  // (state index, its analysis)
  std::vector<std::string> labels;                    // of those states
  CompressionCurve compression;                       // the states the fit is made from
  ConsolidationFit fit;                               // empty (points = 0) when too few states
  std::string no_fit_reason;                          // why no fit was tried; empty when one was
  std::string pressure_name;
  double reduced_per_absolute = 1;     // the reduced pressure of a unit absolute one (P* = a P / F0, ...)
  std::vector<ProbeDirection> probes;  // a yield-surface probe's directions ([path] type "probe")
  // Equilibrium states of a sheared cell, not analysed: the density field lays a state out in a
  // rectangle (system_state.hpp, is_sheared).
  int sheared_skipped = 0;
};

// The analysis settings of a scene (mesh, histogram bins, tolerances).
AnalysisSettings analysis_settings(const Scene& scene, double pressure);

// Settings given on the command line, each replacing the run's stored [analysis] value.
struct AnalysisOverrides {
  std::optional<double> mesh_per_a;
  std::optional<int> supersampling, histogram_bins;
};

// Analyses under the run's stored scene (its [analysis] settings, with `overrides`). `write`:
// store the results in the file (crash-safe). `bootstrap`: the fit's errors.
RunAnalysis analyze_run(const std::string& path, bool write, const AnalysisOverrides& overrides = {},
                        const BootstrapOptions& bootstrap = {});

}  // namespace cohdem
