#include "host/protocol/remaining_estimate.hpp"

#include <algorithm>
#include <cmath>

namespace cohdem {

void RemainingEstimate::Mean::add(double s) {
  seconds.push_back(s);
  if (window > 0 && seconds.size() > window) seconds.erase(seconds.begin());
}

double RemainingEstimate::Mean::value() const {
  if (seconds.empty()) return NAN;
  double sum = 0;
  for (const double s : seconds) sum += s;
  return sum / double(seconds.size());
}

RemainingEstimate::RemainingEstimate(std::vector<PlannedSample> samples, int concurrent)
    : samples_(std::move(samples)), concurrent_(std::max(1, concurrent)) {
  for (const PlannedSample& s : samples_) {
    next_.push_back(std::clamp(s.saved, 0, int(s.plan.size())));
    running_.emplace_back(-1, 0.0);
  }
}

void RemainingEstimate::finished(int sample, int index, double wall_seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  const Stage& st = samples_[sample].plan[index];
  by_state_[{samples_[sample].type, index}].add(wall_seconds);
  by_likeness_.try_emplace({st.kind, st.branch}, Mean{{}, kRecent}).first->second.add(wall_seconds);
  if (st.kind == Stage::Kind::relax) relaxations_.add(wall_seconds);
  next_[sample] = std::max(next_[sample], index + 1);
  running_[sample] = {-1, 0.0};
}

void RemainingEstimate::abandon(int sample) {
  std::lock_guard<std::mutex> lock(mutex_);
  next_[sample] = int(samples_[sample].plan.size());
  running_[sample] = {-1, 0.0};
}

void RemainingEstimate::running(int sample, int index, double elapsed) {
  std::lock_guard<std::mutex> lock(mutex_);
  running_[sample] = {index, elapsed};
}

double RemainingEstimate::state_seconds(int sample, int index) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_seconds_locked(sample, index);
}

// The same state of another sample of the type first: the states of one plan differ in cost by
// far more than samples do (an aggregation, the first compression, a step of the decompression).
double RemainingEstimate::state_seconds_locked(int sample, int index) const {
  const Stage& st = samples_[sample].plan[index];
  if (st.kind == Stage::Kind::fluid) return 0.0;  // drawn, not stepped
  if (const auto same = by_state_.find({samples_[sample].type, index}); same != by_state_.end())
    return same->second.value();
  if (const auto alike = by_likeness_.find({st.kind, st.branch}); alike != by_likeness_.end())
    return alike->second.value();
  return st.kind == Stage::Kind::relax ? relaxations_.value() : NAN;
}

double RemainingEstimate::campaign_seconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  double total = 0;
  int with_work = 0;
  for (size_t s = 0; s < samples_.size(); ++s) {
    const int size = int(samples_[s].plan.size());
    if (next_[s] < size) ++with_work;
    for (int j = next_[s]; j < size; ++j) {
      double state = state_seconds_locked(int(s), j);
      if (j == running_[s].first && std::isfinite(state)) state = std::max(0.0, state - running_[s].second);
      total += state;  // NaN propagates: a state without an estimate leaves the campaign's open
    }
  }
  return total / std::clamp(with_work, 1, concurrent_);
}

}  // namespace cohdem
