#pragma once
// The dense peer states as engine states, for the host-side benchmarks (moduli, rendering).
#include <string>

#include "bench/lammps_data.hpp"
#include "host/state/system_state.hpp"
#include "kernels/contact_law.hpp"

namespace cohdem::app {

// The dense peer state A of N disks, read or tiled as peer_state_a_source (workloads.hpp) says.
PeerState peer_state_a(const std::string& data_dir, int n);

// The state's contacts (overlapping pairs) found on a grid of bins, with their elastic normal
// forces; the peer files carry no history, so F_T = Gamma = 0.
SystemState with_contacts(const PeerState& peer, const ContactParams& params);

}  // namespace cohdem::app
