#pragma once
// The one place where what a subcommand threw becomes its exit status (exit_codes.hpp) and its
// message. Subcommands throw typed errors and leave the reporting to main.cpp; `cohdem run`,
// which must finish its campaign summary and agree with its MPI ranks on one status, maps what
// it catches through the same function.
#include <exception>
#include <stdexcept>
#include <string>

namespace cohdem::app {

// An input a subcommand refuses before it writes anything: an option value that the input file
// rules out (a --state it does not hold), an output in the way. The message names both.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The exit status of an error, by its type:
//   bad input (2): BadInput, SceneError, and an input file that cannot be used (InputFileError,
//     DamagedRunFile among them);
//   a numerical failure (4): NumericalFailure;
//   a stop asked for (130, 143): Interrupted, by its signal;
//   anything else (1): an output that cannot be written (OutputError: a full disk) or any error
//     the input does not explain.
int exit_status_of(const std::exception& e);

// Prints "cohdem: CONTEXT MESSAGE" on stderr, once, and returns exit_status_of(e).
int report_error(const std::exception& e, const std::string& context = "");

}  // namespace cohdem::app
