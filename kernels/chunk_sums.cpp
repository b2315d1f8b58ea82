#include "chunk_sums.hpp"

namespace cohdem {

std::vector<double> combine_partials(const PartialsView& partials, const std::vector<bool>& is_max) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), partials);
  std::vector<double> total(h.extent(1), 0.0);
  for (size_t c = 0; c < total.size(); ++c) total[c] = combined_column(h, int(c), is_max[c]);
  return total;
}

}  // namespace cohdem
