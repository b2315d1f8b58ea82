#pragma once
// The two ways a file fails a command, kept apart because they call for different remedies (and
// exit statuses, apps/exit_status.cpp): an input file the command cannot use is the user's to
// mend; an output the system would not take (a full disk, a folder without permission) is not a
// fault of the input at all.
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace cohdem {

// An input file the command cannot use: missing, of another kind or format, malformed, damaged,
// or without what the command reads from it (a state's moduli). The message names the file and
// the problem.
class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file that could not be written, created, replaced or made durable. The message names the
// file and the system's reason ("No space left on device").
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The system's reason for a failed file operation, in words: a permission problem says
// "permission denied", the others as the system says them ("No space left on device").
inline std::string reason_of(int err) {
  if (err == EACCES || err == EPERM) return "permission denied";
  return std::strerror(err);
}

}  // namespace cohdem
