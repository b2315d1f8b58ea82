#pragma once
// Random non-overlapping disks in a square periodic cell, by random sequential insertion.
#include <cstdint>

#include "host/scene/scene.hpp"
#include "host/state/system_state.hpp"
#include "kernels/periodic_cell.hpp"

namespace cohdem {

// Reproducible uniform numbers in [0, 1) from a seed, the same on every platform.
class UniformRandom {
 public:
  explicit UniformRandom(std::uint64_t seed);
  double next();  // 53 random bits
 private:
  std::uint64_t state_;
};

// N disks with diameters uniform in [d_min, d_max], masses m (d/a)^2, inertia m d^2 / 8, in a
// square cell sized for solid fraction phi, at rest. Throws SceneError, naming sample.phi, if
// insertion stalls.
SystemState random_sample(const GrainsSpec& grains, int n, double phi, std::uint64_t seed);

// Bins along each side of the square grid that the overlap tests of the preparations use: bins
// at least d_max wide, and at most 2 sqrt(n) + 3 of them, so that a dilute sample (sample.phi =
// 1e-9) does not allocate a bin for every empty patch of its cell.
int bins_per_side(double side, double d_max, int n);

}  // namespace cohdem
