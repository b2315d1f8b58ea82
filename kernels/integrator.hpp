#pragma once
// Velocity-Verlet integration of translations and rotations in the deforming cell. Velocities are
// relative to the affine flow; their equation of motion is m dv/dt = F - m (dL/dt L^-1) v.
#include "chunk_sums.hpp"
#include "contacts.hpp"
#include "particles.hpp"
#include "periodic_cell.hpp"

namespace cohdem {

// Local (non-viscous, "Cundall") damping, a numerical device for quasi-static relaxation: each
// force component is reduced by lambda |f| when it pushes along the velocity component and
// raised when it brakes it, f - lambda |f| sign(v). It vanishes with the unbalanced force, so
// equilibrium states are those of the contact law; the stored forces stay the physical ones.
// Branch-free: the sign of a velocity component is a coin toss in a rearranging packing, and a
// branch on it cost a misprediction per component (half the step time of a loose state).
KOKKOS_INLINE_FUNCTION double locally_damped(double f, double v, double lambda) {
  const double cut = dm::copysign(lambda * dm::abs(f), v);  // a sign-bit operation
  return v != 0.0 ? f - cut : f;
}

// The kicks of an undamped scene skip the damping term at compile time.
template <bool Damped>
KOKKOS_INLINE_FUNCTION double kick_force(double f, double v, double lambda) {
  return Damped ? locally_damped(f, v, lambda) : f;
}

// Subtracts a uniform velocity: the mass-weighted mean that gather_and_kick sums (local damping
// does not conserve momentum, and a uniform drift is a free mode of the periodic cell that
// nothing would ever stop).
void remove_velocity(const Particles& particles, double ux, double uy);

// First half-kick and drift: v += dt/2 a, s += dt v / L_mid, theta += dt omega; writes the
// kinematics rows the pair kernel reads (all but the radius, which only pack_kinematics writes;
// with the predicted end-of-step velocity) and the largest displacement since `s_ref` (cell
// `after`).
// `mid` carries the mid-step lengths and strain rates.
void kick_and_drift(const Particles& particles, double dt, const PeriodicCell& mid, const PeriodicCell& after,
                    Vec2View s_ref, double local_damping, PartialsView particle_partials);

// Gathers per-pair forces onto the disks in fixed order, then the second half-kick; fills the
// kinetic energies (with the spin energy of disks free of any interaction apart), the momentum
// and mass, and the largest unbalanced force and moment of the chunk partials.
void gather_and_kick(const Particles& particles, const Contacts& contacts, double dt, const PeriodicCell& mid,
                     double local_damping, PartialsView particle_partials);

}  // namespace cohdem
