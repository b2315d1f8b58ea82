#pragma once
// Velocity-Verlet integration of translations and rotations in the deforming cell. Velocities are
// relative to the affine flow; their equation of motion is m dv/dt = F - m (dL/dt L^-1) v.
#include "chunk_sums.hpp"
#include "contacts.hpp"
#include "particles.hpp"
#include "periodic_cell.hpp"

namespace cohdem {

// First half-kick and drift: v += dt/2 a, s += dt v / L_mid, theta += dt omega; writes the
// predicted end-of-step velocity and the largest displacement since `s_ref` (cell `after`).
// `mid` carries the mid-step lengths and strain rates.
void kick_and_drift(const Particles& particles, double dt, const PeriodicCell& mid,
                    const PeriodicCell& after, Vec2View s_ref, PartialsView particle_partials);

// Gathers per-pair forces onto the disks in fixed order, then the second half-kick; fills the
// kinetic energies (with the spin energy of disks free of any interaction apart) and the
// largest unbalanced force and moment of the chunk partials.
void gather_and_kick(const Particles& particles, const Contacts& contacts, double dt,
                     const PeriodicCell& mid, PartialsView particle_partials);

}  // namespace cohdem
