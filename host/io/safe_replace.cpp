#include "host/io/safe_replace.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "host/io/file_errors.hpp"

namespace cohdem::run_file_detail {

namespace fs = std::filesystem;

void fsync_path(const std::string& path, bool directory) {
  const int fd = ::open(path.c_str(), O_RDONLY | (directory ? O_DIRECTORY : 0));
  if (fd < 0) throw OutputError(path + ": cannot open for fsync: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw OutputError(path + ": fsync failed: " + std::strerror(err));
}

std::string directory_of(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? "." : dir.string();
}

void write_aside_and_rename(const std::string& path, const std::function<void(const std::string& tmp)>& write) {
  const std::string tmp = path + ".tmp";
  try {
    write(tmp);
    fsync_path(tmp, false);
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  fsync_path(directory_of(path), true);
}

void edit_copy_and_rename(const std::string& path, const std::function<void(const std::string& tmp)>& edit) {
  write_aside_and_rename(path, [&](const std::string& tmp) {
    // A stale .tmp is the remains of an interrupted rewrite: overwrite it.
    fs::copy_file(path, tmp, fs::copy_options::overwrite_existing);
    edit(tmp);
  });
}

}  // namespace cohdem::run_file_detail
