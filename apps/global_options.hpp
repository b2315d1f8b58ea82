#pragma once
// The options given before the subcommand (`cohdem --threads N SUBCOMMAND ...`), and the Kokkos
// session that honours them.
#include <CLI/CLI.hpp>

#include <functional>

namespace cohdem::app {

// More threads than any machine this runs on has cores: a typing error, refused at parse time
// rather than handed to the OpenMP runtime.
constexpr int kMaxThreads = 1024;

struct GlobalOptions {
  int threads = 0;  // 0: OMP_NUM_THREADS, or the idle cores (core_count.hpp)
};

void add_global_options(CLI::App& app, GlobalOptions& options);

// The CPU threads a command runs on: --threads, else OMP_NUM_THREADS, else the cores idle at
// this moment (a note on stderr when some are busy). 0 in a build without OpenMP.
int cpu_threads(const GlobalOptions& options);
// Whether the user chose the thread count (--threads or OMP_NUM_THREADS).
bool threads_given(const GlobalOptions& options);
// The cores idle now (core_count.hpp), with a note on stderr when some are busy.
int idle_cores_noted();

// Runs `body` with Kokkos up, on the requested thread count; returns its exit status. Kokkos
// comes up only after the command line is parsed, and only for the subcommands that run kernels.
int with_kokkos(const GlobalOptions& options, const std::function<int()>& body);

}  // namespace cohdem::app
