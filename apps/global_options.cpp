#include "global_options.hpp"

#include <Kokkos_Core.hpp>

#include "cli_checks.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace cohdem::app {

void add_global_options(CLI::App& app, GlobalOptions& options) {
  app.add_option("--threads", options.threads, "number of CPU threads (default: OMP_NUM_THREADS or all cores)")
      ->check(whole_in(1, kMaxThreads));
}

int with_kokkos(const GlobalOptions& options, const std::function<int()>& body) {
#if defined(_OPENMP)
  if (options.threads > 0) omp_set_num_threads(options.threads);
#endif
  Kokkos::ScopeGuard guard;
  return body();
}

}  // namespace cohdem::app
