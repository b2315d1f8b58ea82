#include "host/protocol/random_sample.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "kernels/spatial_order.hpp"

namespace cohdem {

UniformRandom::UniformRandom(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 1) {}

double UniformRandom::next() {
  // splitmix64: small, fast, and fixed by its definition (unlike std:: distributions).
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * 0x1.0p-53;
}

SystemState random_sample(const GrainsSpec& grains, int n, double phi, std::uint64_t seed) {
  UniformRandom rng(seed);
  SystemState st;
  ParticleSnapshot& p = st.particles;
  p.resize(n);
  double area = 0.0;
  for (int k = 0; k < n; ++k) {
    const double d = grains.d_min + (grains.d_max - grains.d_min) * rng.next();
    p.diameter[k] = d;
    p.mass[k] = grains.mass_max * (d / grains.d_max) * (d / grains.d_max);
    p.inertia[k] = p.mass[k] * d * d / 8.0;
    area += M_PI * d * d / 4.0;
  }
  const double side = std::sqrt(area / phi);
  st.cell.length[0] = st.cell.length[1] = side;

  // Overlap tests look at the 3x3 bins around a candidate.
  const int nb = bins_per_side(side, grains.d_max, n);
  std::vector<std::vector<int>> bins(size_t(nb) * nb);
  const long long max_attempts = 2000LL * n + 100000;
  long long attempts = 0;
  for (int k = 0; k < n; ++k) {
    for (;;) {
      if (++attempts > max_attempts) {
        // The scene asks for what the preparation cannot do: a bad input, like any refused key.
        std::ostringstream msg;
        msg << "sample.phi = " << phi << " cannot be reached: random sequential insertion stalled after placing " << k
            << " of " << n << " disks; allowed: a lower sample.phi for these grains";
        throw SceneError(msg.str());
      }
      const double sx = rng.next(), sy = rng.next();
      const int bx = std::min(nb - 1, int(sx * nb)), by = std::min(nb - 1, int(sy * nb));
      bool free = true;
      for (int oy = -1; oy <= 1 && free; ++oy) {
        for (int ox = -1; ox <= 1 && free; ++ox) {
          for (int q : bins[size_t((bx + ox + nb) % nb) + size_t(nb) * ((by + oy + nb) % nb)]) {
            const double dx = side * PeriodicCell::wrap_reduced(p.sx[q] - sx);
            const double dy = side * PeriodicCell::wrap_reduced(p.sy[q] - sy);
            const double lim = 0.5 * (p.diameter[q] + p.diameter[k]);
            if (dx * dx + dy * dy < lim * lim) {
              free = false;
              break;
            }
          }
        }
      }
      if (!free) continue;
      p.sx[k] = sx;
      p.sy[k] = sy;
      bins[size_t(bx) + size_t(nb) * by].push_back(k);
      break;
    }
  }
  // Inserted at random places, stored along a space-filling curve (kernels/spatial_order.hpp).
  st.particles = reordered(p, hilbert_order(p, st.cell.length));
  return st;
}

int bins_per_side(double side, double d_max, int n) {
  const double most = 2.0 * std::sqrt(double(n)) + 3.0;
  return std::max(1, int(std::min(side / d_max, most)));
}

}  // namespace cohdem
