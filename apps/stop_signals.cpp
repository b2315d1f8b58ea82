#include "stop_signals.hpp"

#include <csignal>

#include "host/dynamics/interruption.hpp"

namespace cohdem::app {
namespace {

// Every signal is caught alike: tools such as timeout(1) send one to the process and another to
// its group, and a second one must not kill a run that is stopping cleanly (SIGKILL still does).
extern "C" void on_stop_signal(int signal) { request_stop(signal); }

}  // namespace

void catch_stop_signals() {
  struct sigaction action = {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a wait for the workers returns, to pass the signal on
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace cohdem::app
