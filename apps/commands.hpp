#pragma once
// Subcommands of the cohdem program. Each returns the process exit status.
#include <optional>
#include <string>
#include <vector>

#include "host/analysis/consolidation_fit.hpp"

namespace cohdem::app {

struct RunOptions {
  std::string scene_path;
  std::string output;   // overrides [output] directory when not empty
  bool check_only = false;
};
int run_command(const RunOptions& options);

int info_command(const std::string& run_file);

struct ModuliOptionsCli {
  std::string file;
  int state = -1;               // every state when negative
  bool geometric = false;
  double pivot_tolerance = 1e-12;
  bool write = true;
};
// Exit status 0, 2 for a bad file or index, 3 when a state is unstable.
int moduli_command(const ModuliOptionsCli& options);

struct RenderOptionsCli {
  std::string file, output;
  int state = -1;             // the last state when negative
  bool all = false;           // every state, OUT_NNNNN.png
  std::string kind = "network";
  int width = 1600;
  double max_width = 0, force_scale = 0, magnification = 0;
  bool fill = false, distant_blue = false;
  int samples = 8;
};
// Exit status 0, or 2 with a message naming the problem.
int render_command(const RenderOptionsCli& options);

struct AnalyzeOptionsCli {
  std::vector<std::string> files;
  // Unset: each run's stored [analysis] settings.
  std::optional<double> mesh_per_a;
  std::optional<int> supersampling, bins;
  bool write = true;
  int bootstrap = BootstrapOptions{}.replicates;  // replicates behind the consolidation fits' errors
};
int analyze_command(const AnalyzeOptionsCli& options);
// Runs scripts/plot_run.py; its exit status (2 for bad input).
int plot_command(const std::vector<std::string>& files, const std::string& directory);

struct BenchOptions {
  std::string data_dir;       // LAMMPS data files of the peer states (main.cpp: the build tree's by default)
  std::string sizes = "1400,5600,10976";
  std::string states = "A,A-cohesive,B-cohesive";
  std::string threads = "1,2";
  int steps = 20000;
  double local_damping = 0.0;  // lambda of the kicks (the shipped scenes relax with 0.3)
  int repeats = 1;            // timed blocks of `steps` per measurement: the fastest and the median
  bool scalar_pairs = false;  // the scalar pair loop even where the build has the AVX-512 one
  bool moduli = false;        // the moduli benchmark instead of the step kernels
  std::string moduli_sizes = "1400,5600,10976,98784,113400";
  bool render = false;        // the rendering benchmark instead
  std::string render_sizes = "10976,98784,113400";
  int render_width = 2048;
  // Child mode: one measurement in this process.
  bool child = false;
  int child_n = 0;
  std::string child_state;
};
int bench_command(const BenchOptions& options, const std::string& self_path);
int moduli_bench(const BenchOptions& options);
int render_bench(const BenchOptions& options);

}  // namespace cohdem::app
