#include "host/protocol/preparation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "host/protocol/random_sample.hpp"
#include "kernels/periodic_cell.hpp"
#include "kernels/spatial_order.hpp"

namespace cohdem {
namespace {

// Square bins (bins_per_side): an overlap test looks at the 3x3 bins around a disk.
class Bins {
 public:
  Bins(double side, double d_max, int n) : nb_(bins_per_side(side, d_max, n)), members_(size_t(nb_) * nb_) {}
  int of(double sx, double sy) const {
    const int bx = std::min(nb_ - 1, int(sx * nb_)), by = std::min(nb_ - 1, int(sy * nb_));
    return bx + nb_ * by;
  }
  void insert(int bin, int k) { members_[bin].push_back(k); }
  void erase(int bin, int k) {
    auto& m = members_[bin];
    m.erase(std::find(m.begin(), m.end(), k));
  }
  template <class F>
  bool none_around(int bin, F&& overlaps) const {
    const int bx = bin % nb_, by = bin / nb_;
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox)
        for (int q : members_[size_t((bx + ox + nb_) % nb_) + size_t(nb_) * ((by + oy + nb_) % nb_)])
          if (overlaps(q)) return false;
    return true;
  }

 private:
  int nb_;
  std::vector<std::vector<int>> members_;
};

}  // namespace

SystemState hard_disk_fluid(const GrainsSpec& grains, int n, double phi, std::uint64_t seed, int sweeps) {
  SystemState st = random_sample(grains, n, phi, seed);
  ParticleSnapshot& p = st.particles;
  const double side = st.cell.length[0];
  Bins bins(side, grains.d_max, n);
  std::vector<int> bin_of(n);
  for (int k = 0; k < n; ++k) {
    bin_of[k] = bins.of(p.sx[k], p.sy[k]);
    bins.insert(bin_of[k], k);
  }
  UniformRandom rng(seed ^ 0x5DEECE66Dull);
  double step = 0.1 * grains.d_min;  // real units; adapted each sweep
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    int accepted = 0;
    for (int k = 0; k < n; ++k) {
      const double sx = fold_reduced(p.sx[k] + step * (2.0 * rng.next() - 1.0) / side);
      const double sy = fold_reduced(p.sy[k] + step * (2.0 * rng.next() - 1.0) / side);
      const int bin = bins.of(sx, sy);
      const bool free = bins.none_around(bin, [&](int q) {
        if (q == k) return false;
        const double dx = side * PeriodicCell::wrap_reduced(p.sx[q] - sx);
        const double dy = side * PeriodicCell::wrap_reduced(p.sy[q] - sy);
        const double lim = 0.5 * (p.diameter[q] + p.diameter[k]);
        return dx * dx + dy * dy < lim * lim;
      });
      if (!free) continue;
      ++accepted;
      p.sx[k] = sx;
      p.sy[k] = sy;
      if (bin != bin_of[k]) {
        bins.erase(bin_of[k], k);
        bins.insert(bin, k);
        bin_of[k] = bin;
      }
    }
    const double rate = double(accepted) / n;
    step = std::clamp(step * (rate > 0.5 ? 1.2 : 0.8), 1e-4 * grains.d_min, 0.5 * grains.d_min);
  }
  st.particles = reordered(p, hilbert_order(p, st.cell.length));
  return st;
}

void maxwell_velocities(ParticleSnapshot& p, double v0, std::uint64_t seed, bool rotation) {
  UniformRandom rng(seed ^ 0x9E3779B97F4A7C15ull);
  const int n = p.size();
  auto gaussian = [&] {  // Box-Muller; 1 - u avoids log(0)
    const double u = 1.0 - rng.next(), w = rng.next();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * w);
  };
  double px = 0, py = 0, mass = 0;
  for (int k = 0; k < n; ++k) {
    p.vx[k] = gaussian();
    p.vy[k] = gaussian();
    p.omega[k] = 0.0;
    px += p.mass[k] * p.vx[k];
    py += p.mass[k] * p.vy[k];
    mass += p.mass[k];
  }
  double v2 = 0;
  for (int k = 0; k < n; ++k) {
    p.vx[k] -= px / mass;
    p.vy[k] -= py / mass;
    v2 += p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k];
  }
  const double scale = v2 > 0 ? v0 / std::sqrt(v2 / n) : 0.0;
  for (int k = 0; k < n; ++k) {
    p.vx[k] *= scale;
    p.vy[k] *= scale;
  }
  // Drawn after the translations, so that these are the same with rotation or without.
  // Equipartition: the one rotational degree of freedom carries half the translational energy,
  // <I omega^2> = m V0^2 / 2 with I = m d^2 / 8, i.e. omega of standard deviation 2 V0 / d.
  if (rotation)
    for (int k = 0; k < n; ++k) p.omega[k] = gaussian() * 2.0 * v0 / p.diameter[k];
}

int cluster_count(int n, const ContactSnapshot& c) {
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  int clusters = n;
  for (int p = 0; p < c.size(); ++p) {
    const int a = root(c.i[p]), b = root(c.j[p]);
    if (a != b) {
      parent[std::max(a, b)] = std::min(a, b);
      --clusters;
    }
  }
  return clusters;
}

}  // namespace cohdem
