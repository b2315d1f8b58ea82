#pragma once
// Velocity-Verlet integration of translations and rotations in the deforming cell. Velocities are
// relative to the affine flow; their equation of motion is m dv/dt = F - m (dL/dt L^-1) v.
#include "chunk_sums.hpp"
#include "contact_params.hpp"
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

// The three integration kernels as functors over chunks of kChunk disks, so that the chunks of
// several samples can share one launch (batched_launch.hpp). `damped` picks the locally damped
// kick per chunk: samples of one batch may differ in it.

// What both kicks share: the step, the damping and the disks' motion and loads they read; and
// the choice, per chunk, of the damped or undamped body and of the sheared or rectangular cell's
// (`Kernel::run<Damped, Sheared>`): a rectangular cell runs the code it always ran, neither
// paying for the shear's terms nor rounding otherwise.
template <class Kernel>
struct KickKernel {
  int n = 0;
  double dt = 0.0, lambda = 0.0;
  bool damped = false, sheared = false;
  Vec2View v, f;
  ScalarView omega, torque, m, inertia;

  void set_step(const Particles& particles, double step, double local_damping, const PeriodicCell& mid);

  KOKKOS_INLINE_FUNCTION void operator()(int chunk) const {
    const Kernel& k = static_cast<const Kernel&>(*this);
    if (damped) {
      if (sheared)
        k.template run<true, true>(chunk);
      else
        k.template run<true, false>(chunk);
    } else {
      if (sheared)
        k.template run<false, true>(chunk);
      else
        k.template run<false, false>(chunk);
    }
  }
};

// First half-kick and drift: v += dt/2 a, s += dt v / L_mid, theta += dt omega; writes the
// kinematics rows the pair kernel reads (all but the radius, which only pack_kinematics writes;
// with the predicted end-of-step velocity) and the largest displacement since `s_ref` (cell
// `after`). `mid` carries the mid-step lengths and strain rates.
struct KickAndDriftKernel : KickKernel<KickAndDriftKernel> {
  PeriodicCell mid, after;
  Vec2View s, s_ref;
  ScalarView theta;
  KinematicsView kin;
  PartialsView partials;

  template <bool Damped, bool Sheared>
  KOKKOS_INLINE_FUNCTION void run(int chunk) const;
};

// Gathers per-pair forces onto the disks in fixed order, then the second half-kick; fills the
// kinetic energies (with the spin energy of disks free of any interaction apart), the momentum
// and mass, the virial and its dashpot response (StepTotals::viscous), and the largest
// unbalanced force and moment of the chunk partials.
struct GatherAndKickKernel : KickKernel<GatherAndKickKernel> {
  PeriodicCell mid;
  Vec2View fp, rp;
  ScalarView ti, tj, alpha;
  IndexView first_off, second_off, second_pairs;
  StateView state;
  PartialsView partials;

  template <bool Damped, bool Sheared>
  KOKKOS_INLINE_FUNCTION void run(int chunk) const;
};

template <class Kernel>
void KickKernel<Kernel>::set_step(const Particles& particles, double step, double local_damping,
                                  const PeriodicCell& mid) {
  n = particles.size();
  dt = step;
  lambda = local_damping;
  damped = local_damping > 0.0;
  sheared = mid.tilt != 0.0 || mid.shear_rate != 0.0;
  v = particles.velocity();
  f = particles.force();
  omega = particles.angular_velocity();
  torque = particles.torque();
  m = particles.mass();
  inertia = particles.inertia();
}

// Subtracts a uniform velocity: the mass-weighted mean that gather_and_kick sums (local damping
// does not conserve momentum, and a uniform drift is a free mode of the periodic cell that
// nothing would ever stop).
struct RemoveVelocityKernel {
  int n = 0;
  double ux = 0.0, uy = 0.0;
  Vec2View v;

  KOKKOS_INLINE_FUNCTION void operator()(int chunk) const {
    const int stop = dm::min(n, (chunk + 1) * kChunk);
    for (int k = chunk * kChunk; k < stop; ++k) {
      v(k, 0) -= ux;
      v(k, 1) -= uy;
    }
  }
};

KickAndDriftKernel kick_and_drift_kernel(const Particles& particles, double dt, const PeriodicCell& mid,
                                         const PeriodicCell& after, Vec2View s_ref, double local_damping,
                                         PartialsView particle_partials);
GatherAndKickKernel gather_and_kick_kernel(const Particles& particles, const Contacts& contacts, double dt,
                                           const PeriodicCell& mid, double local_damping,
                                           PartialsView particle_partials);
RemoveVelocityKernel remove_velocity_kernel(const Particles& particles, double ux, double uy);

// Each kernel launched alone.
void remove_velocity(const Particles& particles, double ux, double uy);
void kick_and_drift(const Particles& particles, double dt, const PeriodicCell& mid, const PeriodicCell& after,
                    Vec2View s_ref, double local_damping, PartialsView particle_partials);
void gather_and_kick(const Particles& particles, const Contacts& contacts, double dt, const PeriodicCell& mid,
                     double local_damping, PartialsView particle_partials);

}  // namespace cohdem

#include "integrator_kernels.hpp"
