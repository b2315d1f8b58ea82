#include "program_files.hpp"

#include <filesystem>
#include <system_error>

namespace cohdem::app {

namespace fs = std::filesystem;

std::string this_program(const char* argv0) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0) : exe.string();
}

std::string program_file(const std::string& name) {
  // The test programs (BUILD/tests/) find the build tree's share/ the same way.
  const fs::path bin = fs::path(this_program("cohdem")).parent_path();
  return (bin.parent_path() / "share" / "cohdem" / name).string();
}

}  // namespace cohdem::app
