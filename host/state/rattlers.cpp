#include "host/state/rattlers.hpp"

#include <cmath>

namespace cohdem {

std::vector<bool> find_rattlers(const std::vector<int>& i, const std::vector<int>& j, const std::vector<double>& f_n,
                                int n, double zero_force) {
  std::vector<bool> rattler(n, false);
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> carrying(n, 0);
    for (std::size_t q = 0; q < i.size(); ++q) {
      if (std::abs(f_n[q]) <= zero_force || rattler[i[q]] || rattler[j[q]]) continue;
      ++carrying[i[q]];
      ++carrying[j[q]];
    }
    for (int k = 0; k < n; ++k) {
      if (!rattler[k] && carrying[k] < 2) {
        rattler[k] = true;
        changed = true;
      }
    }
  }
  return rattler;
}

}  // namespace cohdem
