#pragma once
// The peer benchmark's states: LAMMPS data files (atom_style sphere, 2D), read by the project's
// reader (host/io/lammps_data_file.hpp) with the benchmark's masses.
#include <string>

#include "kernels/snapshot.hpp"

namespace cohdem::app {

struct PeerState {
  ParticleSnapshot particles;  // reduced positions; masses m = d^2 (areal density 4/pi)
  double length[2] = {0, 0};
};

// Throws std::runtime_error naming the file and line on malformed input.
PeerState read_lammps_data(const std::string& path);

// The state repeated `tiles` x `tiles` times (a periodic state stays one).
PeerState tiled(const PeerState& peer, int tiles);

}  // namespace cohdem::app
