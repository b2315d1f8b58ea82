#pragma once
// Sample statistics shared by the campaign summary, `cohdem analyze` and the consolidation fits.
#include <algorithm>
#include <cmath>
#include <cstddef>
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

// Half the width of the central 68% of `v`, between its 15.87th and 84.13th percentiles (linear
// between order statistics): the standard deviation for a normal sample, and unmoved by a few
// far values such as bootstrap replicates whose fit wandered off. 0 for fewer than two values.
inline double central_half_width(std::vector<double> v) {
  if (v.size() < 2) return 0.0;
  std::sort(v.begin(), v.end());
  const auto quantile = [&](double q) {
    const double h = q * double(v.size() - 1);
    const std::size_t k = std::size_t(h);
    return k + 1 < v.size() ? v[k] + (h - double(k)) * (v[k + 1] - v[k]) : v.back();
  };
  return (quantile(0.8413) - quantile(0.1587)) / 2;
}

}  // namespace cohdem
