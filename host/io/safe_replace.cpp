#include "host/io/safe_replace.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "host/io/file_errors.hpp"

namespace cohdem::run_file_detail {

namespace fs = std::filesystem;

std::string file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

namespace {

// Copies the file `from` into a new file `to`, with the system's reason on failure (a full disk
// says so: std::filesystem::copy_file reports it as an I/O error).
void copy_bytes(const std::string& from, const std::string& to) {
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) throw OutputError(from + ": cannot be read to copy it: " + reason_of(errno));
  const int out = ::open(to.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (out < 0) {
    const int err = errno;
    ::close(in);
    throw OutputError(to + ": cannot be created: " + reason_of(err));
  }
  std::vector<char> buffer(1 << 20);
  int err = 0;
  for (;;) {
    const ssize_t got = ::read(in, buffer.data(), buffer.size());
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      err = errno;
      break;
    }
    if (got == 0) break;
    for (ssize_t done = 0; done < got && err == 0;) {
      const ssize_t put = ::write(out, buffer.data() + done, std::size_t(got - done));
      if (put < 0 && errno == EINTR) continue;
      if (put < 0) err = errno;
      else done += put;
    }
    if (err) break;
  }
  ::close(in);
  if (::close(out) != 0 && err == 0) err = errno;
  if (err) throw OutputError(from + ": cannot be copied to " + to + ": " + reason_of(err));
}

}  // namespace

void fsync_path(const std::string& path, bool directory) {
  const int fd = ::open(path.c_str(), O_RDONLY | (directory ? O_DIRECTORY : 0));
  if (fd < 0) throw OutputError(path + ": cannot open for fsync: " + reason_of(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw OutputError(path + ": fsync failed: " + reason_of(err));
}

std::string directory_of(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? "." : dir.string();
}

std::string foreign_temporary(const std::string& tmp) {
  struct stat st;
  if (::lstat(tmp.c_str(), &st) != 0)
    return errno == ENOENT ? std::string() : tmp + ": cannot be examined: " + reason_of(errno);
  if (S_ISREG(st.st_mode)) return {};
  return tmp + ": is " + file_kind(st.st_mode) +
         ", where cohdem writes a temporary file; it is none of cohdem's (cohdem writes regular files only), so it "
         "is left as it is: remove or rename it, then run again";
}

void clear_temporary(const std::string& tmp) {
  if (const std::string problem = foreign_temporary(tmp); !problem.empty()) throw InputFileError(problem);
  if (::unlink(tmp.c_str()) != 0 && errno != ENOENT)
    throw OutputError(tmp + ": a stale temporary file cannot be removed: " + reason_of(errno));
}

void write_aside_and_rename(const std::string& path, const std::function<void(const std::string& tmp)>& write) {
  const std::string tmp = path + ".tmp";
  // A regular file there is the remains of an interrupted write of ours; anything else is named.
  clear_temporary(tmp);
  try {
    write(tmp);
    fsync_path(tmp, false);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw OutputError(path + ": cannot be replaced by " + tmp + ": " + reason_of(errno));
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  fsync_path(directory_of(path), true);
}

void edit_copy_and_rename(const std::string& path, const std::function<void(const std::string& tmp)>& edit) {
  write_aside_and_rename(path, [&](const std::string& tmp) {
    copy_bytes(path, tmp);
    edit(tmp);
  });
}

}  // namespace cohdem::run_file_detail
