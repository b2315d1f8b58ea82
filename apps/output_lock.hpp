#pragma once
// One writer per output folder: `cohdem run` holds an advisory lock (flock) on
// DIR/.cohdem.lock while it writes there, the file holding its PID. A second run on the same
// folder is refused at once, naming the holder; the kernel drops the lock when its holder dies,
// however it dies, so a killed run never blocks its resume.
#include <string>

namespace cohdem::app {

// Why a run could not write into `directory` (created if missing), or "" when it can: a file in
// the way, a parent that is not a writable folder, a name too long. Checked at `run --check` and
// before any work, so that a run never fails on its output path after it started.
std::string output_folder_problem(const std::string& directory);

class OutputLock {
 public:
  // Takes the lock of `directory`, creating the folder if needed. Returns "" on success, else
  // the message saying who holds it (or why the lock file cannot be opened).
  std::string acquire(const std::string& directory);
  ~OutputLock();

  OutputLock() = default;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace cohdem::app
