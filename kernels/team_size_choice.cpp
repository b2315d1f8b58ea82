#include "team_size_choice.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>

#include "kokkos_types.hpp"

namespace cohdem {
namespace {

// Of every this many launches, the first few try each other size once (a machine's state moves:
// its cores' cache traffic, another process) and the rest take the best.
constexpr long long kCycle = 32;
// Weight of the newest launch in a size's moving average.
constexpr double kWeight = 0.3;

std::mutex choices_mutex;
int fixed_size = 0;
// One choice per threads per sample, for the life of the process.
std::map<int, std::unique_ptr<TeamSizeChoice>> choices;

}  // namespace

TeamSizeChoice::TeamSizeChoice(int most) {
  for (int size = 1; size <= std::max(1, most); size *= 2) sizes_.push_back(size);
  cost_.assign(sizes_.size(), -1.0);
  taken_.assign(sizes_.size(), 0);
}

std::string TeamSizeChoice::summary() const {
  std::string text;
  for (size_t k = 0; k < sizes_.size(); ++k) {
    if (!text.empty()) text += ", ";
    text += std::to_string(sizes_[k]) + (sizes_[k] == 1 ? " thread in " : " threads in ") + std::to_string(taken_[k]) +
            " launches";
  }
  return text;
}

int TeamSizeChoice::next() {
  for (size_t k = 0; k < sizes_.size(); ++k)
    if (cost_[k] < 0.0) return sizes_[k];
  size_t best = 0;
  for (size_t k = 1; k < sizes_.size(); ++k)
    if (cost_[k] < cost_[best]) best = k;
  // Launches 1 .. candidates - 1 of each cycle try the others, in turn.
  const long long slot = launches_ % kCycle;
  if (slot >= 1 && slot < (long long)sizes_.size()) return sizes_[(best + size_t(slot)) % sizes_.size()];
  return sizes_[best];
}

void TeamSizeChoice::record(int size, double seconds_per_disk_step) {
  ++launches_;
  for (size_t k = 0; k < sizes_.size(); ++k) {
    if (sizes_[k] != size) continue;
    ++taken_[k];
    cost_[k] = cost_[k] < 0.0 ? seconds_per_disk_step : (1.0 - kWeight) * cost_[k] + kWeight * seconds_per_disk_step;
  }
}

TeamSizing team_sizing_for(int samples) {
#if defined(KOKKOS_ENABLE_CUDA)
  (void)samples;
  return {128, nullptr};  // chunks of 8 disks: 1400 disks and their pairs give each thread a few chunks
#else
  // Every thread busy: the threads shared among the samples, a team each.
  const int threads = std::max(1, ExecSpace().concurrency());
  const int most = std::max(1, threads / std::max(1, std::min(samples, threads)));
  std::lock_guard<std::mutex> lock(choices_mutex);
  if (fixed_size > 0) return {std::min(fixed_size, most), nullptr};
  if (most == 1) return {1, nullptr};
  std::unique_ptr<TeamSizeChoice>& choice = choices[most];
  if (!choice) choice = std::make_unique<TeamSizeChoice>(most);
  return {choice->next(), choice.get()};
#endif
}

void record_launch(const TeamSizing& sizing, double seconds, double disk_steps) {
  if (!sizing.choice || disk_steps <= 0.0) return;
  std::lock_guard<std::mutex> lock(choices_mutex);
  sizing.choice->record(sizing.size, seconds / disk_steps);
}

std::string team_size_summary() {
  std::lock_guard<std::mutex> lock(choices_mutex);
  std::string text;
  for (const auto& [most, choice] : choices) {
    if (!text.empty()) text += "; ";
    text += choice->summary();
  }
  return text.empty() ? text : "team sizes chosen by timing: " + text;
}

void fix_team_size(int size) {
  std::lock_guard<std::mutex> lock(choices_mutex);
  fixed_size = std::max(0, size);
}

}  // namespace cohdem
