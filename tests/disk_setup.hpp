#pragma once
// Small hand-built systems for the kernel tests.
#include <vector>

#include "kernels/dem_core.hpp"

namespace cohdem::test {

struct Disk {
  double x, y, d, m;
  double vx = 0, vy = 0, omega = 0;
};

// Places the disks (real coordinates) in `cell` with inertia m d^2 / 8.
inline void place(DemCore& core, const std::vector<Disk>& disks, const PeriodicCell& cell) {
  ParticleSnapshot p;
  p.resize(int(disks.size()));
  for (size_t k = 0; k < disks.size(); ++k) {
    const Disk& q = disks[k];
    p.sx[k] = fold_reduced(q.x / cell.length[0]);
    p.sy[k] = fold_reduced(q.y / cell.length[1]);
    p.vx[k] = q.vx;
    p.vy[k] = q.vy;
    p.omega[k] = q.omega;
    p.diameter[k] = q.d;
    p.mass[k] = q.m;
    p.inertia[k] = q.m * q.d * q.d / 8.0;
  }
  copy_to_device(p, core.particles());
}

inline PeriodicCell square_cell(double side) {
  PeriodicCell c;
  c.length[0] = c.length[1] = side;
  return c;
}

// Real separation r_1 - r_0 of the first two disks.
inline void separation(const DemCore& core, const PeriodicCell& cell, double& rx, double& ry) {
  const ParticleSnapshot p = copy_to_host(core.particles());
  cell.separation(p.sx[0], p.sy[0], p.sx[1], p.sy[1], rx, ry);
}

inline NeighborSettings neighbors_for(const ContactParams& p, double skin = 0.1, double d_max = 1.0) {
  return NeighborSettings{p.f0 > 0 ? p.d0 : 0.0, skin, d_max};
}

// The history of one contact between disks 0 and 1 (spring parts of F_T and Gamma), for
// DemCore::set_contacts.
inline ContactSnapshot one_contact_history(double f_t, double gamma) {
  ContactSnapshot h;
  const int q = h.add_pair(0, 1, kContact);
  h.tangential_force[q] = f_t;
  h.rolling_moment[q] = gamma;
  return h;
}

// Two unit disks along x at the overlap where the static normal force is zero, spinning at
// +omega and -omega: their contact points move together (no slip) while they turn relative to
// each other at 2 omega, against a rolling spring holding `gamma`.
inline void place_counter_rotating_pair(DemCore& core, const PeriodicCell& cell, double omega, double gamma) {
  const ContactParams& p = core.params();
  const double dist = 1.0 - p.f0 / p.k_n;
  place(core, {{5.0, 5.0, 1.0, 1.0, 0.0, 0.0, omega}, {5.0 + dist, 5.0, 1.0, 1.0, 0.0, 0.0, -omega}}, cell);
  core.set_contacts(one_contact_history(0.0, gamma));
}

// Damping ratio of the normal dashpot for a restitution coefficient e.
inline double zeta_of(double e) {
  const double l = std::log(e);
  return e >= 1.0 ? 0.0 : -l / std::sqrt(M_PI * M_PI + l * l);
}

}  // namespace cohdem::test
