#include "lammps_data.hpp"

#include "host/io/lammps_data_file.hpp"

namespace cohdem::app {

PeerState read_lammps_data(const std::string& path) {
  const LammpsData data = cohdem::read_lammps_data(path);
  PeerState st;
  st.particles = data.particles;
  st.length[0] = data.length[0];
  st.length[1] = data.length[1];
  // The peers' masses, whatever the file's density column: m = d^2 (bench/peers/lammps/README.md).
  ParticleSnapshot& p = st.particles;
  for (int k = 0; k < p.size(); ++k) {
    p.mass[k] = p.diameter[k] * p.diameter[k];
    p.inertia[k] = p.mass[k] * p.diameter[k] * p.diameter[k] / 8.0;
  }
  return st;
}

PeerState tiled(const PeerState& peer, int tiles) {
  PeerState out;
  const int n = peer.particles.size();
  out.particles.resize(n * tiles * tiles);
  out.length[0] = peer.length[0] * tiles;
  out.length[1] = peer.length[1] * tiles;
  int k = 0;
  for (int ty = 0; ty < tiles; ++ty) {
    for (int tx = 0; tx < tiles; ++tx) {
      for (int q = 0; q < n; ++q, ++k) {
        out.particles.sx[k] = (peer.particles.sx[q] + tx) / tiles;
        out.particles.sy[k] = (peer.particles.sy[q] + ty) / tiles;
        out.particles.diameter[k] = peer.particles.diameter[q];
        out.particles.mass[k] = peer.particles.mass[q];
        out.particles.inertia[k] = peer.particles.inertia[q];
      }
    }
  }
  return out;
}

}  // namespace cohdem::app
