#pragma once
// The balance of the static forces (MODEL.md section 5): elastic and adhesive normal forces, the
// spring parts of the tangential force and of the rolling moment. A dashpot force is motion, not
// balance: a tiny relative velocity in a stiff dashpot can carry a whole force tolerance while
// the kinetic energy stays far below its own, so the force and moment criteria are taken on the
// static forces, and the dashpot share of each disk's net force is measured beside them.
#include "contacts.hpp"
#include "particles.hpp"

namespace cohdem {

struct StaticBalance {
  double max_force = 0.0, max_moment = 0.0;                  // largest net static force, moment on a disk
  double max_dashpot_force = 0.0, max_dashpot_moment = 0.0;  // largest net dashpot force, moment on a disk
  double virial[2][2] = {{0, 0}, {0, 0}};                    // sum over pairs of static F_ij^a r_ij^b
};

// From the pair arrays of the last force evaluation (static normal force, tangential and rolling
// springs, separations) and the disks' total forces and torques gathered by that evaluation.
// Gathered in the fixed order of gather_and_kick and summed per chunk: bitwise the same for any
// thread count.
StaticBalance static_balance(const Particles& particles, const Contacts& contacts);

}  // namespace cohdem
