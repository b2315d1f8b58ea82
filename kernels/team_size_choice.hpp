#pragma once
// The threads per team of the team path's CPU launches, chosen by measurement where the samples
// leave threads to spare (a lone sample on several cores). Whether a second thread pays for one
// small sample depends on what the threads' cores share: on one 2-core virtual machine, one
// sample of 1400 disks stepped 1.76 times faster on 2 threads than on 1 in one hour and 0.87
// times as fast in the next (docs/PERFORMANCE.md, "Threads per sample"). So each launch is
// timed, and the team size with the least wall time per disk-step is taken, the others tried
// again now and then. A sample's states are bitwise the same for any team size
// (tests/test_team_steps.cpp), so the choice moves only the time.
#include <string>
#include <vector>

namespace cohdem {

class TeamSizeChoice {
 public:
  // Team sizes to try: powers of 2 up to `most` (the threads per sample).
  explicit TeamSizeChoice(int most);
  // The team size of the next launch.
  int next();
  // The wall time of the launch just made with `size`, per disk-step.
  void record(int size, double seconds_per_disk_step);
  int candidates() const { return int(sizes_.size()); }
  // "1 thread in 120 launches, 2 threads in 3400": the sizes taken so far.
  std::string summary() const;

 private:
  std::vector<int> sizes_;
  std::vector<double> cost_;  // moving average of the seconds per disk-step; < 0 not yet tried
  std::vector<long long> taken_;  // launches made with each size
  long long launches_ = 0;
};

// Threads per team for a launch of `samples` samples on this backend, and the choice behind it
// (nullptr where there is no choice: a GPU's thread blocks, a fixed size, as many samples as
// threads).
struct TeamSizing {
  int size = 1;
  TeamSizeChoice* choice = nullptr;
};
TeamSizing team_sizing_for(int samples);
// Tells the choice behind `sizing` (if any) how long its launch took for `disk_steps` disk-steps.
void record_launch(const TeamSizing& sizing, double seconds, double disk_steps);

// The team sizes the process's choices took so far ("" where none chose): for the end of a run.
std::string team_size_summary();

// Fixes the team size of the CPU launches to `size` threads (at most the threads per sample), or
// returns to choosing it by measurement with 0, the default. For tests and benchmarks that need
// a given team size.
void fix_team_size(int size);

}  // namespace cohdem
