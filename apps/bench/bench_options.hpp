#pragma once
// The options of `cohdem bench` (apps/command_bench.cpp declares them on the command line), and
// the host-side benchmarks that read them.
#include <string>
#include <vector>

namespace cohdem::app {

struct BenchOptions {
  std::string data_dir;  // LAMMPS data files of the peer states (by default the build tree's)
  std::vector<int> sizes{1400, 5600, 10976};
  std::vector<std::string> states{"A", "A-cohesive", "B-cohesive"};  // workloads.hpp
  std::vector<int> thread_counts{1, 2};
  std::vector<int> batches{1};  // samples stepped together (copies of the state), per measurement
  // Stepping paths (kernels/team_steps.hpp): "team", many steps per launch, and "device", the
  // device-wide kernels, a launch per phase of each step.
  std::vector<std::string> paths{"team"};
  int steps = 20000;
  double local_damping = 0.0;  // lambda of the kicks (the shipped scenes relax with 0.3)
  int repeats = 1;             // timed blocks of `steps` per measurement: the fastest and the median
  bool scalar_pairs = false;   // the scalar pair loop even where the build has the AVX-512 one
  bool moduli = false;         // the moduli benchmark instead of the step kernels
  std::vector<int> moduli_sizes{1400, 5600, 10976, 98784, 113400};
  bool render = false;  // the rendering benchmark instead
  std::vector<int> render_sizes{10976, 98784, 113400};
  int render_width = 2048;
  // Child mode: one measurement of the step kernels in this process.
  bool child = false;
  int child_n = 0;
  int child_batch = 1;
  std::string child_state;
  std::string child_path = "team";
};

// `cohdem bench --moduli` (moduli_bench.cpp) and `--render` (render_bench.cpp); exit status 0.
int moduli_bench(const BenchOptions& options);
int render_bench(const BenchOptions& options);

}  // namespace cohdem::app
