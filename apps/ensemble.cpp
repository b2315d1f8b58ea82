#include "ensemble.hpp"

#include <cstdlib>

#include "exit_codes.hpp"

#if defined(COHDEM_WITH_MPI)
#include <mpi.h>
#endif

namespace cohdem::app {
namespace {

// Open MPI's and PMIx's launchers (mpirun, srun) set these in every rank's environment.
bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

}  // namespace

Ensemble start_ensemble(int* argc, char*** argv) {
  Ensemble e;
#if defined(COHDEM_WITH_MPI)
  if (!launched_by_mpi()) return e;
  MPI_Init(argc, argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &e.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &e.size);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, e.rank, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &e.ranks_on_node);
  MPI_Comm_free(&node);
  e.mpi = true;
#else
  (void)argc;
  (void)argv;
  (void)launched_by_mpi;
#endif
  return e;
}

void ensemble_barrier(const Ensemble& e) {
#if defined(COHDEM_WITH_MPI)
  if (e.mpi) MPI_Barrier(MPI_COMM_WORLD);
#else
  (void)e;
#endif
}

int ensemble_worst_exit(const Ensemble& e, int status) {
#if defined(COHDEM_WITH_MPI)
  if (!e.mpi) return status;
  const int mine = exit_severity(status);
  int worst = 0;
  MPI_Allreduce(&mine, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return exit_of_severity(worst);
#else
  (void)e;
  return status;
#endif
}

void finish_ensemble(const Ensemble& e) {
#if defined(COHDEM_WITH_MPI)
  if (e.mpi) MPI_Finalize();
#else
  (void)e;
#endif
}

}  // namespace cohdem::app
