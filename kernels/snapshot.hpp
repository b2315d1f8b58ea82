#pragma once
// Plain host copies of the particle and contact arrays: the one boundary where data leaves the
// kernels (output, stiffness matrix, analysis, rendering) or enters them (restart, preparation).
#include <vector>

#include "contacts.hpp"
#include "particles.hpp"

namespace cohdem {

struct ParticleSnapshot {
  std::vector<double> sx, sy, vx, vy, theta, omega, diameter, mass, inertia, fx, fy, torque;
  int size() const { return int(sx.size()); }
  void resize(int n);
};

// Interacting pairs only (state != 0), sorted by (i, j).
struct ContactSnapshot {
  std::vector<int> i, j;
  std::vector<unsigned char> state;
  std::vector<double> normal_force, tangential_force, rolling_moment;
  int size() const { return int(i.size()); }
};

ParticleSnapshot copy_to_host(const Particles& particles);
void copy_to_device(const ParticleSnapshot& snapshot, Particles& particles);

ContactSnapshot copy_to_host(const Contacts& contacts);
// Builds a pair list holding exactly the snapshot's pairs and history (CSR rows included); the
// per-pair outputs are zero. Used to carry history into the next neighbor build.
void copy_to_device(const ContactSnapshot& snapshot, int n_particles, Contacts& contacts);

}  // namespace cohdem
