#include "core_count.hpp"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace cohdem::app {
namespace {

// Jiffies of the whole machine from the first line of /proc/stat: busy and total.
struct CpuTimes {
  unsigned long long busy = 0, total = 0;
  bool read = false;
};

CpuTimes read_cpu_times() {
  CpuTimes t;
  std::ifstream in("/proc/stat");
  std::string line;
  if (!std::getline(in, line) || line.rfind("cpu ", 0) != 0) return t;
  std::istringstream fields(line.substr(4));
  // user nice system idle iowait irq softirq steal: idle and iowait are the idle time.
  unsigned long long v[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (auto& x : v) fields >> x;
  for (int k = 0; k < 8; ++k) t.total += v[k];
  t.busy = t.total - v[3] - v[4];
  t.read = true;
  return t;
}

}  // namespace

int usable_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1L, sysconf(_SC_NPROCESSORS_ONLN));
}

int idle_cores(double sample_seconds) {
  const int usable = usable_cores();
  const CpuTimes a = read_cpu_times();
  std::this_thread::sleep_for(std::chrono::duration<double>(sample_seconds));
  const CpuTimes b = read_cpu_times();
  if (!a.read || !b.read || b.total <= a.total) return usable;
  const long online = std::max(1L, sysconf(_SC_NPROCESSORS_ONLN));
  // Busy cores of the whole machine (this process sleeps meanwhile, so they are others').
  const double busy = double(b.busy - a.busy) / double(b.total - a.total) * double(online);
  // A core counts as busy from 60% of its time: a process that only wakes now and then
  // (an editor, a shell) leaves it to the threads.
  const int busy_cores = int(std::floor(busy + 0.4));
  return std::clamp(int(std::min<long>(usable, online - busy_cores)), 1, usable);
}

}  // namespace cohdem::app
