#include "chunk_sums.hpp"

#include <algorithm>

namespace cohdem {

std::vector<double> combine_partials(const PartialsView& partials, const std::vector<bool>& is_max) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), partials);
  const int cols = int(h.extent(1));
  std::vector<double> total(cols, 0.0);
  for (size_t r = 0; r < h.extent(0); ++r) {
    for (int c = 0; c < cols; ++c) {
      total[c] = is_max[c] ? std::max(total[c], h(r, c)) : total[c] + h(r, c);
    }
  }
  return total;
}

}  // namespace cohdem
