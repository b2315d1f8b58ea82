#pragma once
// The estimate of the wall time a campaign has left, from the wall times its states took so far
// in this process: a state is expected to take what the same state of the other samples took, or
// else what the last states alike in kind and branch took (docs/PERFORMANCE.md, "Progress
// estimates").
// It is an estimate, shown apart from a state's budget; progress lines only read it, nothing of a
// run depends on it. Thread-safe: samples stepped together report from their own threads.
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include "host/protocol/loading_program.hpp"

namespace cohdem {

// A sample of this process: its type, its plan, and the states it has saved already.
struct PlannedSample {
  SampleType type = SampleType::type1;
  std::vector<Stage> plan;
  int saved = 0;
};

class RemainingEstimate {
 public:
  // `concurrent`: samples stepped at once (a batch), whose states' wall times overlap.
  RemainingEstimate(std::vector<PlannedSample> samples, int concurrent);

  // State `index` of sample `sample` took `wall_seconds`.
  void finished(int sample, int index, double wall_seconds);
  // The sample has nothing more to do (complete, stopped, interrupted).
  void abandon(int sample);
  // Sample `sample` is in state `index` since `elapsed` wall seconds.
  void running(int sample, int index, double elapsed);

  // Wall seconds that state `index` of `sample` is expected to take in all; NaN when nothing
  // alike was measured yet.
  double state_seconds(int sample, int index) const;
  // Wall seconds left to this process's samples; NaN while a state left has no estimate.
  double campaign_seconds() const;

 private:
  // The states alike in cost: one kind, one branch (a compression state, an aggregation, ...).
  using Likeness = std::pair<Stage::Kind, Branch>;
  // The mean wall time of the last `window` states added (of all of them when `window` is 0).
  struct Mean {
    std::vector<double> seconds;
    size_t window = 0;  // 0: every state
    void add(double s);
    double value() const;
  };
  double state_seconds_locked(int sample, int index) const;

  std::vector<PlannedSample> samples_;
  std::vector<int> next_;                        // the first state not finished, per sample
  std::vector<std::pair<int, double>> running_;  // per sample: state and its elapsed seconds
  int concurrent_ = 1;
  std::map<std::pair<SampleType, int>, Mean> by_state_;  // the same state of the same type
  // States alike follow a trend along a branch (a compression step costs less as the packing
  // stiffens), so they are remembered by their last few.
  static constexpr size_t kRecent = 3;
  std::map<Likeness, Mean> by_likeness_;
  Mean relaxations_{{}, kRecent};  // the last relaxations: the resort of a relaxation unlike any before
  mutable std::mutex mutex_;
};

}  // namespace cohdem
