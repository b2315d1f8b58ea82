#include "plot_runs.hpp"

#include <fmt/core.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "program_files.hpp"

extern char** environ;

namespace cohdem::app {

// Debian's Python, the one with matplotlib and h5py (scripts/setup.sh installs them).
constexpr const char* kPython = "/usr/bin/python3";

int plot_runs(const std::vector<std::string>& run_files, const std::string& directory) {
  const std::string script = program_file("plot_run.py");
  if (!std::filesystem::is_regular_file(script))
    throw std::runtime_error(script + ": the plot script is missing (cmake --install puts it there)");
  // The arguments go to the script as they are, through no shell: any file name is safe.
  std::vector<std::string> args = {kPython, script};
  args.insert(args.end(), run_files.begin(), run_files.end());
  args.insert(args.end(), {"-o", directory});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);  // this program's lines before the script's
  pid_t pid = 0;
  if (const int e = posix_spawn(&pid, kPython, nullptr, nullptr, argv.data(), environ); e != 0)
    throw std::runtime_error(fmt::format("{}: cannot start {}: {}", script, kPython, std::strerror(e)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(fmt::format("{}: waiting for it: {}", script, std::strerror(errno)));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace cohdem::app
