#pragma once
// The exit statuses of the cohdem program, a name for each meaning (README.md, "The program").
// Scripts such as scripts/extremes.sh tell the outcomes of a run apart by them. Which error
// gives which status is decided in one place, exit_status.cpp.

namespace cohdem::app {

constexpr int kExitSuccess = 0;
// An error the input does not explain: a file that cannot be written (a full disk), under any
// subcommand; a `cohdem bench` measurement that failed.
constexpr int kExitFailure = 1;
// A bad command line, scene or file; the message names the option, the key or the file.
constexpr int kExitBadInput = 2;
// `cohdem run`: a state missed equilibrium within its budget (the message names the criteria).
constexpr int kExitNotEquilibrated = 3;
// `cohdem moduli`: a state is mechanically unstable (its factorization failed). The same status
// as a missed equilibrium: in both, a state the command was asked for failed its goal.
constexpr int kExitUnstableState = 3;
// `cohdem run`: a NaN or an infinity in the dynamics (host/state/finite_watchdog.hpp).
constexpr int kExitNumericalFailure = 4;

// `cohdem run` stopped by SIGINT or SIGTERM between two steps (128 + the signal, as a shell
// reports a process the signal killed); the run files keep every state saved before.
constexpr int kExitInterrupted = 130;  // SIGINT
constexpr int kExitTerminated = 143;   // SIGTERM

// The status of several processes (a campaign's workers or ranks) is the worst of theirs: a bad
// input first (nothing of it can run), then a stop asked for, a numerical failure, an error, a
// missed goal.
constexpr int kExitOrder[] = {kExitSuccess,    kExitNotEquilibrated, kExitFailure, kExitNumericalFailure,
                              kExitTerminated, kExitInterrupted,     kExitBadInput};
constexpr int kExitKinds = sizeof(kExitOrder) / sizeof(kExitOrder[0]);
constexpr int exit_severity(int status) {
  for (int k = 0; k < kExitKinds; ++k)
    if (kExitOrder[k] == status) return k;
  return 2;  // a status of no meaning here (a crashed or unstartable process): an error
}
constexpr int exit_of_severity(int severity) { return kExitOrder[severity]; }
constexpr int worse_exit(int a, int b) {
  return exit_of_severity(exit_severity(a) >= exit_severity(b) ? exit_severity(a) : exit_severity(b));
}

}  // namespace cohdem::app
