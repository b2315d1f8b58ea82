#include "host/dynamics/interruption.hpp"

#include <csignal>

namespace cohdem {
namespace {

volatile std::sig_atomic_t pending = 0;

}  // namespace

void request_stop(int signal) { pending = signal; }

int stop_requested() { return pending; }

void stop_if_requested() {
  const int signal = pending;
  if (signal != 0) throw Interrupted(signal, "interrupted by " + signal_name(signal));
}

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace cohdem
