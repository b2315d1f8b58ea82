#include "campaign_workers.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <stdexcept>

#include "exit_codes.hpp"
#include "host/dynamics/interruption.hpp"

namespace cohdem::app {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  int sample;
  Clock::time_point start;
};

// This process's environment, for a worker. Unbound threads: a 1-thread worker bound by
// OMP_PROC_BIND would sit on the first core of its place list, every worker on the same one.
std::vector<std::string> worker_environment() {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string v = *e;
    if (v.rfind("OMP_PROC_BIND=", 0) == 0 || v.rfind("OMP_PLACES=", 0) == 0) continue;
    env.push_back(v);
  }
  env.push_back("OMP_PROC_BIND=false");
  return env;
}

pid_t start_worker(const WorkerPlan& plan, int sample) {
  std::vector<std::string> args = {plan.self, "--threads", std::to_string(plan.threads)};
  args.insert(args.end(), plan.run_args.begin(), plan.run_args.end());
  args.push_back("--sample-index");
  args.push_back(std::to_string(sample));
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env = worker_environment();
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a worker process: ") + std::strerror(errno));
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec: this process may run OpenMP threads.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    // Its own process group: a terminal's Ctrl-C reaches the parent alone, which passes it on
    // once and waits for the workers.
    setpgid(0, 0);
    if (getppid() != parent) _exit(kExitFailure);  // the parent died before the line above
    execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

std::vector<WorkerEnd> run_workers(const WorkerPlan& plan, const std::vector<int>& samples,
                                   const std::function<void(const WorkerEnd&)>& finished) {
  std::vector<WorkerEnd> ends;
  std::map<pid_t, Running> running;
  size_t next = 0;
  bool passed_on = false;  // a stop signal passed to the workers
  while (next < samples.size() || !running.empty()) {
    if (const int signal = stop_requested(); signal != 0) {
      next = samples.size();  // no new worker; those running stop between two steps
      if (!passed_on)
        for (const auto& [pid, r] : running) kill(pid, signal);
      passed_on = true;
      if (running.empty()) break;
    }
    while (next < samples.size() && int(running.size()) < plan.jobs) {
      running[start_worker(plan, samples[next])] = {samples[next], Clock::now()};
      ++next;
    }
    int wstatus = 0;
    const pid_t pid = waitpid(-1, &wstatus, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;  // a signal: the loop's head passes a stop on
      throw std::runtime_error(std::string("waiting for the worker processes: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    WorkerEnd end;
    end.sample = it->second.sample;
    end.seconds = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    if (WIFEXITED(wstatus)) {
      end.status = WEXITSTATUS(wstatus);
    } else {
      end.status = kExitFailure;
      end.signal = WIFSIGNALED(wstatus) ? WTERMSIG(wstatus) : 0;
    }
    running.erase(it);
    ends.push_back(end);
    if (finished) finished(end);
  }
  return ends;
}

}  // namespace cohdem::app
