#pragma once
// The plots of analysed run files: scripts/plot_run.py (matplotlib), run from beside the program
// (program_files.hpp), so that an installed or moved program draws them as the build tree does.
#include <string>
#include <vector>

namespace cohdem::app {

// Runs the plot script on `run_files`, into `directory`; returns its exit status (2 for a file it
// cannot plot). Throws std::runtime_error naming the script when it is missing or cannot start.
int plot_runs(const std::vector<std::string>& run_files, const std::string& directory);

}  // namespace cohdem::app
