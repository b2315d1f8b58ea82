#pragma once
// The dense peer states as engine states, for the host-side benchmarks (moduli, rendering).
#include <string>

#include "bench/lammps_data.hpp"
#include "host/state/system_state.hpp"
#include "kernels/contact_law.hpp"

namespace cohdem::app {

// The peer state repeated `tiles` x `tiles` times (a periodic state stays one).
PeerState tiled(const PeerState& peer, int tiles);

// The dense peer state A of N disks (1400, 5600, 10976), or a tiling past 1e5 disks: the 10976
// one 3 x 3 (98784) or the 1400 one 9 x 9 (113400).
PeerState peer_state_a(const std::string& data_dir, int n);

// The state's contacts (overlapping pairs) found on a grid of bins, with their elastic normal
// forces; the peer files carry no history, so F_T = Gamma = 0.
SystemState with_contacts(const PeerState& peer, const ContactParams& params);

}  // namespace cohdem::app
