#include "global_options.hpp"

#include <Kokkos_Core.hpp>

#include <fmt/core.h>

#include <cstdlib>

#include "cli_checks.hpp"
#include "core_count.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace cohdem::app {

void add_global_options(CLI::App& app, GlobalOptions& options) {
  app.add_option("--threads", options.threads,
                 "number of CPU threads (default: OMP_NUM_THREADS, or the cores idle at the start)")
      ->check(whole_in(1, kMaxThreads));
}

int idle_cores_noted() {
  const int usable = usable_cores(), idle = idle_cores();
  if (idle < usable)
    fmt::print(stderr, "cohdem: {} of {} cores busy with other work: running on {} of them (--threads chooses)\n",
               usable - idle, usable, idle);
  return idle;
}

bool threads_given(const GlobalOptions& options) {
  const char* env = std::getenv("OMP_NUM_THREADS");
  return options.threads > 0 || (env && *env);
}

int cpu_threads(const GlobalOptions& options) {
#if defined(_OPENMP)
  if (options.threads > 0) return options.threads;
  const char* env = std::getenv("OMP_NUM_THREADS");
  if (env && *env) return omp_get_max_threads();
  return idle_cores_noted();
#else
  (void)options;
  return 0;
#endif
}

int with_kokkos(const GlobalOptions& options, const std::function<int()>& body) {
#if defined(_OPENMP)
  omp_set_num_threads(cpu_threads(options));
#endif
  Kokkos::ScopeGuard guard;
  return body();
}

}  // namespace cohdem::app
