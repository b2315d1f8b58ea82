#pragma once
// Storage order of the disks along a space-filling curve: neighbours in space become neighbours
// in memory, so the pair kernel finds the second disk of a pair in cache.
#include <vector>

#include "snapshot.hpp"

namespace cohdem {

// The disks' indices listed along a Hilbert curve through bins of about one mean diameter
// (reduced coordinates in [0, 1)). Disks in the same bin keep their relative order.
std::vector<int> hilbert_order(const ParticleSnapshot& particles, const double length[2]);

// The snapshot with disk k of the result taken from disk order[k] of `particles`.
ParticleSnapshot reordered(const ParticleSnapshot& particles, const std::vector<int>& order);

}  // namespace cohdem
