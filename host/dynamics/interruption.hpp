#pragma once
// A request to stop a run early (SIGINT, SIGTERM: the program's handlers call request_stop). The
// stepping loops (Simulation::relax and advance, the Lockstep) look at it before each step and
// throw Interrupted, so that a run stops between two steps, never inside a state's write, and
// its run file keeps every state saved before.
#include <stdexcept>
#include <string>

namespace cohdem {

class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& message) : std::runtime_error(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Async-signal-safe: records the signal that asks the run to stop.
void request_stop(int signal);
// The signal of the pending request, or 0.
int stop_requested();
// Throws Interrupted when a stop was requested.
void stop_if_requested();
// "SIGINT", "SIGTERM", or "signal N".
std::string signal_name(int signal);

}  // namespace cohdem
