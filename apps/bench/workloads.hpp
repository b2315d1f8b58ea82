#pragma once
// The benchmark workloads: the peer states of apps/bench/peers/lammps (unpacked into the build tree)
// and their contact laws.
#include <string>
#include <vector>

#include "bench/bench_options.hpp"
#include "bench/lammps_data.hpp"
#include "kernels/contact_law.hpp"

namespace cohdem::app {

// The workloads `--states` names: "A", "A-cohesive", "B-cohesive".
const std::vector<std::string>& workload_names();

// The peer data folder: the states CMake unpacked into this build tree.
std::string default_data_dir();

// The data file of one workload ("A", "A-cohesive", "B-cohesive": state A or B) at N disks.
std::string peer_state_file(const std::string& data_dir, const std::string& workload, int n);

// Where a workload's state of N disks comes from: the peer file of N = 1400, 5600 or 10976 as it
// is, or one tiled for the large sizes: the 10976 one 3 x 3 (98784) or 9 x 9 (889056), the 1400
// one 9 x 9 (113400) or 27 x 27 (1020600).
struct TiledPeerFile {
  std::string file;
  int tiles = 1;  // copies along each side
};
TiledPeerFile peer_state_source(const std::string& data_dir, const std::string& workload, int n);
TiledPeerFile peer_state_a_source(const std::string& data_dir, int n);

// The state itself, read and tiled as peer_state_source says.
PeerState peer_state(const std::string& data_dir, const std::string& workload, int n);

// The first peer state the benchmark asks for that is not in the data folder, as a message naming
// its option (--sizes, --moduli-sizes or --render-sizes) and the folder; "" when all are there.
std::string missing_peer_state(const BenchOptions& options);

// "A": the peer model (the model's material without adhesion, rolling as in the LAMMPS input);
// "A-cohesive", "B-cohesive": the model's default material with mu_R/a = 0.005.
ContactParams workload_params(const std::string& state);

}  // namespace cohdem::app
