#include "lammps_data.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace cohdem::app {
namespace {

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

PeerState read_lammps_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read LAMMPS data file '" + path + "'");
  PeerState st;
  long n = -1;
  double lo[2] = {0, 0}, hi[2] = {0, 0};
  std::string line, section;
  int lineno = 0;
  std::vector<double> x, y, d;
  std::vector<long> ids;
  std::map<long, std::array<double, 3>> vel;  // vx, vy, omega_z
  while (std::getline(in, line)) {
    ++lineno;
    const std::string body = line.substr(0, line.find('#'));
    std::istringstream ss(body);
    std::string first;
    if (!(ss >> first)) continue;
    if (first == "Atoms" || first == "Velocities") {
      section = first;
      continue;
    }
    if (section.empty()) {
      if (body.find("atoms") != std::string::npos) n = std::stol(first);
      for (int a = 0; a < 2; ++a) {
        const char* tag = a == 0 ? "xlo" : "ylo";
        if (body.find(tag) != std::string::npos) {
          std::istringstream b(body);
          if (!(b >> lo[a] >> hi[a])) fail(path, lineno, "bad box line");
        }
      }
      continue;
    }
    std::istringstream row(body);
    long id;
    if (!(row >> id)) fail(path, lineno, "bad row");
    if (section == "Atoms") {  // id type diameter density x y z ix iy iz
      int type;
      double diam, density, px, py, pz;
      if (!(row >> type >> diam >> density >> px >> py >> pz)) fail(path, lineno, "bad Atoms row");
      ids.push_back(id);
      d.push_back(diam);
      x.push_back(px);
      y.push_back(py);
    } else {  // id vx vy vz wx wy wz
      double vx, vy, vz, wx, wy, wz;
      if (!(row >> vx >> vy >> vz >> wx >> wy >> wz)) fail(path, lineno, "bad Velocities row");
      vel[id] = {vx, vy, wz};
    }
  }
  if (n < 0 || long(ids.size()) != n) fail(path, lineno, "atom count does not match the Atoms section");
  for (int a = 0; a < 2; ++a) {
    st.length[a] = hi[a] - lo[a];
    if (!(st.length[a] > 0)) fail(path, lineno, "missing or empty box");
  }
  ParticleSnapshot& p = st.particles;
  p.resize(int(n));
  for (int k = 0; k < n; ++k) {
    const double sx = (x[k] - lo[0]) / st.length[0], sy = (y[k] - lo[1]) / st.length[1];
    p.sx[k] = sx - std::floor(sx);
    p.sy[k] = sy - std::floor(sy);
    if (p.sx[k] >= 1.0) p.sx[k] = 0.0;
    if (p.sy[k] >= 1.0) p.sy[k] = 0.0;
    p.diameter[k] = d[k];
    p.mass[k] = d[k] * d[k];
    p.inertia[k] = p.mass[k] * d[k] * d[k] / 8.0;
    const auto v = vel.find(ids[k]);
    if (v != vel.end()) {
      p.vx[k] = v->second[0];
      p.vy[k] = v->second[1];
      p.omega[k] = v->second[2];
    }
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
