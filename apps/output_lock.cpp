#include "output_lock.hpp"

#include <fcntl.h>
#include <fmt/core.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace cohdem::app {
namespace {

// The PID the holder wrote, or "" when the file cannot tell.
std::string holder_of(int fd) {
  char buf[32] = {};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "";
  std::string pid(buf, size_t(n));
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

}  // namespace

std::string output_folder_problem(const std::string& directory) {
  namespace fs = std::filesystem;
  if (directory.empty()) return "the folder name is empty";
  if (directory.size() > PATH_MAX - 64) return fmt::format("the path is too long ({} characters)", directory.size());
  for (const fs::path& part : fs::path(directory))
    if (part.native().size() > NAME_MAX)
      return fmt::format("the name '{}...' is too long ({} characters, at most {})", part.native().substr(0, 16),
                         part.native().size(), NAME_MAX);
  std::error_code ec;
  fs::path at = fs::absolute(directory, ec);
  if (ec) return ec.message();
  // The folder itself, else the nearest existing folder above it, must be a writable folder.
  while (!fs::exists(at, ec)) {
    if (!at.has_parent_path() || at.parent_path() == at) return "no existing folder above it";
    at = at.parent_path();
  }
  if (!fs::is_directory(at, ec)) return fmt::format("'{}' is a file, not a folder", at.string());
  if (access(at.c_str(), W_OK | X_OK) != 0)
    return fmt::format("'{}' cannot be written: {}", at.string(), std::strerror(errno));
  return "";
}

std::string OutputLock::acquire(const std::string& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  const std::string path = (std::filesystem::path(directory) / ".cohdem.lock").string();
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return fmt::format("cannot open the lock file {}: {}", path, std::strerror(errno));
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string pid = holder_of(fd);
    close(fd);
    if (error == EWOULDBLOCK)
      return fmt::format(
          "output folder {} is being written by another cohdem run ({}); wait for it to end, or choose another "
          "folder with -o",
          directory, pid.empty() ? "its PID unknown" : "PID " + pid);
    return fmt::format("cannot lock {}: {}", path, std::strerror(error));
  }
  const std::string pid = std::to_string(getpid()) + "\n";
  if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) != ssize_t(pid.size())) {
    // The lock holds without the PID; a second run then only cannot name this one.
  }
  fd_ = fd;
  return "";
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) close(fd_);  // releases the lock; the file stays, harmless
}

}  // namespace cohdem::app
