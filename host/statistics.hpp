#pragma once
// Sample statistics shared by the campaign summary and `cohdem analyze`.
#include <cmath>
#include <utility>
#include <vector>

namespace cohdem {

// Mean and sample standard deviation (n - 1); the deviation is 0 for fewer than two values, the
// mean 0 for none.
inline std::pair<double, double> mean_and_deviation(const std::vector<double>& v) {
  if (v.empty()) return {0.0, 0.0};
  double mean = 0, sd = 0;
  for (double x : v) mean += x;
  mean /= double(v.size());
  if (v.size() < 2) return {mean, 0.0};
  for (double x : v) sd += (x - mean) * (x - mean);
  return {mean, std::sqrt(sd / double(v.size() - 1))};
}

}  // namespace cohdem
