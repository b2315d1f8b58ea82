#include "exit_status.hpp"

#include <fmt/core.h>

#include <csignal>

#include "exit_codes.hpp"
#include "host/dynamics/interruption.hpp"
#include "host/io/file_errors.hpp"
#include "host/scene/scene.hpp"
#include "host/state/finite_watchdog.hpp"

namespace cohdem::app {

int exit_status_of(const std::exception& e) {
  if (dynamic_cast<const BadInput*>(&e) || dynamic_cast<const SceneError*>(&e) ||
      dynamic_cast<const InputFileError*>(&e))
    return kExitBadInput;
  if (dynamic_cast<const NumericalFailure*>(&e)) return kExitNumericalFailure;
  if (const auto* stop = dynamic_cast<const Interrupted*>(&e))
    return stop->signal() == SIGTERM ? kExitTerminated : kExitInterrupted;
  // OutputError among them: a full disk is no fault of the input.
  return kExitFailure;
}

int report_error(const std::exception& e, const std::string& context) {
  fmt::print(stderr, "cohdem: {}{}\n", context, e.what());
  return exit_status_of(e);
}

}  // namespace cohdem::app
