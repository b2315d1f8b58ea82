#pragma once
// The samples of a campaign in worker processes, a few at a time. Samples are independent and a
// small one (N = 1400) keeps two threads only 60% busy (the fork-join of each kernel launch is
// its fixed cost), so two 1-thread processes finish a campaign sooner than one 2-thread process
// running the samples in turn (docs/PERFORMANCE.md, "Campaigns"). Each worker is this program run
// on one sample (`run --sample-index K`): the same code, the same run file, the same bits, since
// the kernels' results do not depend on the thread count.
#include <functional>
#include <string>
#include <vector>

namespace cohdem::app {

struct WorkerPlan {
  std::string self;                   // this program
  std::vector<std::string> run_args;  // after `--threads T`: run SCENE -o DIR ...
  int threads = 1;                    // per worker
  int jobs = 2;                       // workers at once
};

// What became of one worker.
struct WorkerEnd {
  int sample = 0;        // campaign index
  int status = 0;        // its exit status (exit_codes.hpp); kExitFailure when a signal ended it
  int signal = 0;        // the signal that ended it, or 0
  double seconds = 0.0;  // its wall time
};

// Runs `self --threads T run_args... --sample-index K` for each K of `samples`, in order, at most
// `jobs` at once; `finished` is called as each one ends. The workers die with this process
// (PR_SET_PDEATHSIG): a killed campaign leaves no worker writing behind it, and its run files
// resume as they are. A SIGINT or SIGTERM of this process (stop_signals.hpp) is passed on to the
// running workers, which stop between two steps, and starts no other. Throws std::runtime_error
// when a process cannot be started.
std::vector<WorkerEnd> run_workers(const WorkerPlan& plan, const std::vector<int>& samples,
                                   const std::function<void(const WorkerEnd&)>& finished);

}  // namespace cohdem::app
