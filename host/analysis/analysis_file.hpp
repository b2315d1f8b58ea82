#pragma once
// The analysis of a run stored in its run file (docs/FILE_FORMAT.md): /states/NNNNN/analysis per
// analysed state and /analysis for the consolidation-curve fit. Crash-safe like the appends.
#include <string>
#include <utility>
#include <vector>

#include "host/analysis/consolidation_fit.hpp"
#include "host/analysis/state_analysis.hpp"

namespace cohdem {

// Replaces earlier analysis groups of the same states; `pressure_name` ("P*" or "P/K_N") labels
// the reduced pressures. `fit` may be null (no fit: too few states).
void write_run_analysis(const std::string& path, const std::vector<std::pair<int, StateAnalysis>>& states,
                        const ConsolidationFit* fit, const std::string& pressure_name);

}  // namespace cohdem
