#include "host/io/file_seal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>
#include <tuple>
#include <vector>

#include "host/io/file_errors.hpp"
#include "host/io/hdf5_probe.hpp"
#include "host/io/run_file.hpp"
#include "host/io/safe_replace.hpp"
#include "host/io/sha256.hpp"

namespace cohdem::run_file_detail {

namespace {

constexpr char kMagic[] = "cohdem-seal 1\n";
constexpr unsigned char kHdf5Signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};

// A problem of the file, in words, without its path (file_problem adds none; check_file does).
struct Problem {
  std::string what;
};
[[noreturn]] void refuse(const std::string&, const std::string& what) { throw Problem{what}; }

// Closes a descriptor on every way out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// Why `path` cannot be opened, in words.
[[noreturn]] void refuse_open(const std::string& path, int err) {
  if (err == ENOENT) refuse(path, "no such file");
  if (err == EACCES || err == EPERM) refuse(path, "cannot be read: " + reason_of(err));
  if (err == ELOOP) refuse(path, "cannot be read: a loop of symbolic links");
  if (err == ENOTDIR) refuse(path, "no such file (a part of its path is not a folder)");
  refuse(path, std::string("cannot be read: ") + reason_of(err));
}

// A descriptor of the regular file at `path`, opened without blocking on a FIFO or a device.
int open_regular(const std::string& path, struct stat& st) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) refuse_open(path, errno);
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    refuse_open(path, err);
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    refuse(path, "is " + file_kind(st.st_mode) + ", not a regular file");
  }
  return fd;
}

// Reads up to `bytes` at `offset`; the count read.
std::size_t read_at(const std::string& path, int fd, void* out, std::size_t bytes, off_t offset) {
  std::size_t done = 0;
  while (done < bytes) {
    const ssize_t got = ::pread(fd, static_cast<char*>(out) + done, bytes - done, offset + off_t(done));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) refuse_open(path, errno);
    if (got == 0) break;
    done += std::size_t(got);
  }
  return done;
}

// The SHA-256 of the bytes of `fd` from `offset` to its end.
std::string hash_from(const std::string& path, int fd, off_t offset) {
  Sha256 h;
  std::vector<char> buffer(1 << 20);
  for (;;) {
    const std::size_t got = read_at(path, fd, buffer.data(), buffer.size(), offset);
    if (got == 0) break;
    h.update(buffer.data(), got);
    offset += off_t(got);
  }
  return h.hex();
}

struct Header {
  bool valid = false;
  long long size = 0;
  std::string sha256;
};

Header parse_header(const char* block, std::size_t bytes) {
  Header h;
  const std::string text(block, strnlen(block, bytes));
  long long size = -1;
  char digest[65] = {};
  if (text.rfind(kMagic, 0) != 0) return h;
  if (std::sscanf(text.c_str() + sizeof kMagic - 1, "size %lld\nsha256 %64[0-9a-f]\n", &size, digest) != 2) return h;
  if (size < 0 || std::strlen(digest) != 64) return h;
  // Exactly the text a seal is written as: sscanf lets any run of white space match its spaces.
  if (text != std::string(kMagic) + "size " + std::to_string(size) + "\nsha256 " + digest + "\n") return h;
  h.valid = true;
  h.size = size;
  h.sha256 = digest;
  return h;
}

// Files checked by this process, by path: unchanged since (inode, size, modification time) they
// are not read again.
using Stamp = std::tuple<dev_t, ino_t, off_t, long, long>;
std::mutex checked_mutex;
std::map<std::string, std::pair<Stamp, Seal>> checked;

Stamp stamp_of(const struct stat& st) {
  return {st.st_dev, st.st_ino, st.st_size, long(st.st_mtim.tv_sec), long(st.st_mtim.tv_nsec)};
}

}  // namespace

Seal check_file(const std::string& path, const char* kind) {
  Seal seal = Seal::unsealed;
  if (const std::string problem = file_problem(path, kind, seal); !problem.empty())
    throw DamagedRunFile(path + ": " + problem);
  return seal;
}

std::string file_problem(const std::string& path, const char* kind, Seal& seal) try {
  struct stat st;
  Descriptor d{open_regular(path, st)};
  {
    std::lock_guard<std::mutex> lock(checked_mutex);
    const auto found = checked.find(path);
    if (found != checked.end() && found->second.first == stamp_of(st)) {
      seal = found->second.second;
      return {};
    }
  }
  const std::string not_hdf5 = std::string("not a cohdem ") + kind + " (not an HDF5 file)";
  char block[kSealBytes + 8] = {};
  const std::size_t got = read_at(path, d.fd, block, sizeof block, 0);
  seal = Seal::unsealed;
  if (got >= 8 && std::memcmp(block, kHdf5Signature, 8) == 0) {
    // Written before seals: HDF5 walks it in a child process first, where a crash costs nothing.
    if (const std::string problem = probe_hdf5_file(path); !problem.empty()) refuse(path, problem);
  } else {
    const Header h = parse_header(block, kSealBytes);
    if (!h.valid) {
      const bool hdf5_after = got == sizeof block && std::memcmp(block + kSealBytes, kHdf5Signature, 8) == 0;
      refuse(path, hdf5_after ? std::string("damaged: its seal (the first ") + std::to_string(kSealBytes) +
                                    " bytes, with its length and checksum) is damaged"
                              : not_hdf5);
    }
    if (st.st_size < h.size)
      refuse(path, "truncated or corrupt: it holds " + std::to_string(st.st_size) + " of the " +
                       std::to_string(h.size) + " bytes it was written with");
    if (st.st_size > h.size)
      refuse(path, "damaged: it holds " + std::to_string(st.st_size) + " bytes, more than the " +
                       std::to_string(h.size) + " it was written with");
    if (hash_from(path, d.fd, off_t(kSealBytes)) != h.sha256)
      refuse(path, "damaged: its bytes differ from those it was written with (their SHA-256 checksum does not "
                   "match its seal)");
    seal = Seal::sealed;
  }
  std::lock_guard<std::mutex> lock(checked_mutex);
  checked[path] = {stamp_of(st), seal};
  return {};
} catch (const Problem& p) {
  return p.what;
}

void seal_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) throw OutputError(path + ": cannot be sealed: " + reason_of(errno));
  Descriptor d{fd};
  struct stat st;
  if (::fstat(fd, &st) != 0 || st.st_size < off_t(kSealBytes))
    throw OutputError(path + ": cannot be sealed: it is shorter than its user block");
  std::string header;
  try {
    header = std::string(kMagic) + "size " + std::to_string(st.st_size) + "\nsha256 " +
             hash_from(path, fd, off_t(kSealBytes)) + "\n";
  } catch (const Problem& p) {
    throw OutputError(path + ": cannot be sealed: " + p.what);
  }
  header.resize(kSealBytes, '\0');
  std::size_t done = 0;
  while (done < header.size()) {
    const ssize_t put = ::pwrite(fd, header.data() + done, header.size() - done, off_t(done));
    if (put < 0 && errno == EINTR) continue;
    if (put < 0) throw OutputError(path + ": cannot be sealed: " + reason_of(errno));
    done += std::size_t(put);
  }
}

}  // namespace cohdem::run_file_detail
