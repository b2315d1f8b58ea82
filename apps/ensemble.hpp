#pragma once
// An ensemble of processes over MPI (`mpirun -np K cohdem run SCENE`): the ranks share a
// campaign's samples, rank k taking the samples k, k + K, k + 2K, ... of the campaign's order.
// MPI comes up only in a process that mpirun started (its environment says so), so a plain run
// needs no MPI at run time; a build without MPI is always a single process.
namespace cohdem::app {

struct Ensemble {
  int rank = 0, size = 1;
  int ranks_on_node = 1;  // ranks sharing this machine (they share its cores)
  bool mpi = false;       // MPI initialized (finish it before exit)
};

// Initializes MPI when this process was started by mpirun or srun; a single process otherwise.
Ensemble start_ensemble(int* argc, char*** argv);
// Waits for every rank.
void ensemble_barrier(const Ensemble& e);
// The worst of the ranks' exit statuses (exit_codes.hpp, worse_exit).
int ensemble_worst_exit(const Ensemble& e, int status);
void finish_ensemble(const Ensemble& e);

}  // namespace cohdem::app
