#include "bench/workloads.hpp"

#include <cmath>
#include <exception>
#include <filesystem>

namespace cohdem::app {
namespace {

// "" when `file` exists and reads as a peer state, else the message naming `option` and its value
// `n` (a measurement would otherwise fail in its worker process).
std::string missing(const std::string& option, int n, const std::string& file, const std::string& data_dir) {
  if (std::filesystem::is_regular_file(file)) {
    try {
      read_lammps_data(file);
      return "";
    } catch (const std::exception& e) {
      return option + " " + std::to_string(n) + ": the peer state " + file + " does not read: " + e.what();
    }
  }
  return option + " " + std::to_string(n) + ": no peer state " + file + " (--data '" + data_dir +
         "'; the states of N = 1400, 5600 and 10976 unpack from apps/bench/peers/lammps/data.tar.xz when CMake "
         "configures)";
}

}  // namespace

const std::vector<std::string>& workload_names() {
  static const std::vector<std::string> names{"A", "A-cohesive", "B-cohesive"};
  return names;
}

std::string default_data_dir() { return COHDEM_PEER_DATA_DIR; }

std::string peer_state_file(const std::string& data_dir, const std::string& workload, int n) {
  return data_dir + "/state" + workload.substr(0, 1) + "_" + std::to_string(n) + ".data";
}

TiledPeerFile peer_state_source(const std::string& data_dir, const std::string& workload, int n) {
  struct Tiling {
    int n, from, tiles;
  };
  for (const Tiling& t : {Tiling{98784, 10976, 3}, {113400, 1400, 9}, {889056, 10976, 9}, {1020600, 1400, 27}})
    if (n == t.n) return {peer_state_file(data_dir, workload, t.from), t.tiles};
  return {peer_state_file(data_dir, workload, n), 1};
}

TiledPeerFile peer_state_a_source(const std::string& data_dir, int n) { return peer_state_source(data_dir, "A", n); }

PeerState peer_state(const std::string& data_dir, const std::string& workload, int n) {
  const TiledPeerFile source = peer_state_source(data_dir, workload, n);
  const PeerState peer = read_lammps_data(source.file);
  return source.tiles == 1 ? peer : tiled(peer, source.tiles);
}

std::string missing_peer_state(const BenchOptions& o) {
  const auto first_missing = [&](const std::string& option, const std::vector<int>& sizes) {
    for (int n : sizes) {
      const std::string problem = missing(option, n, peer_state_a_source(o.data_dir, n).file, o.data_dir);
      if (!problem.empty()) return problem;
    }
    return std::string();
  };
  if (o.moduli) return first_missing("--moduli-sizes", o.moduli_sizes);
  if (o.render) return first_missing("--render-sizes", o.render_sizes);
  for (int n : o.sizes) {
    for (const std::string& s : o.states) {
      const std::string problem = missing("--sizes", n, peer_state_source(o.data_dir, s, n).file, o.data_dir);
      if (!problem.empty()) return problem;
    }
  }
  return "";
}

ContactParams workload_params(const std::string& state) {
  ContactParams p;
  const double l = std::log(0.015);
  p.zeta = -l / std::sqrt(M_PI * M_PI + l * l);
  p.k_r = 1e-4 * p.k_n;
  if (state == "A") {
    p.f0 = 0.0;
    p.mu_r = 0.01;
  } else {
    p.f0 = 1.0;
    p.mu_r = 0.005;
  }
  return p;
}

}  // namespace cohdem::app
