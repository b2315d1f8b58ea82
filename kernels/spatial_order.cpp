#include "spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>

namespace cohdem {
namespace {

// Distance along the Hilbert curve of bin (x, y) in a side x side grid, side a power of two.
std::uint64_t hilbert_index(std::uint64_t side, std::uint64_t x, std::uint64_t y) {
  std::uint64_t d = 0;
  for (std::uint64_t s = side / 2; s > 0; s /= 2) {
    const std::uint64_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += s * s * ((3 * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant so that the curve stays continuous
      if (rx == 1) {
        x = side - 1 - x;
        y = side - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

}  // namespace

std::vector<int> hilbert_order(const ParticleSnapshot& p, const double length[2]) {
  const int n = p.size();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (n == 0) return order;
  const double mean_d = std::accumulate(p.diameter.begin(), p.diameter.end(), 0.0) / n;
  const double bins = std::max(length[0], length[1]) / mean_d;
  std::uint64_t side = 1;
  while (double(side) < bins && side < (std::uint64_t(1) << 20)) side *= 2;
  std::vector<std::uint64_t> key(n);
  for (int k = 0; k < n; ++k) {
    auto bin = [&](double s) {
      const double wrapped = s - std::floor(s);
      return std::min<std::uint64_t>(side - 1, std::uint64_t(wrapped * double(side)));
    };
    key[k] = hilbert_index(side, bin(p.sx[k]), bin(p.sy[k]));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  return order;
}

ParticleSnapshot reordered(const ParticleSnapshot& p, const std::vector<int>& order) {
  if (int(order.size()) != p.size()) throw std::invalid_argument("reordered: order has the wrong size");
  ParticleSnapshot out;
  out.resize(p.size());
  ParticleSnapshot::for_each_column([&](const auto& column) {  // every column travels with its disk
    const auto& from = p.*column.values;
    auto& to = out.*column.values;
    for (int k = 0; k < p.size(); ++k) to[k] = from[order[k]];
  });
  return out;
}

}  // namespace cohdem
