#include "integrator.hpp"

#include "batched_launch.hpp"

namespace cohdem {

KickAndDriftKernel kick_and_drift_kernel(const Particles& particles, double dt, const PeriodicCell& mid,
                                         const PeriodicCell& after, Vec2View s_ref, double lambda,
                                         PartialsView partials) {
  KickAndDriftKernel k;
  k.set_step(particles, dt, lambda, mid);
  k.mid = mid;
  k.after = after;
  k.s = particles.reduced_position();
  k.s_ref = s_ref;
  k.theta = particles.rotation();
  k.kin = particles.kinematics();
  k.partials = partials;
  return k;
}

GatherAndKickKernel gather_and_kick_kernel(const Particles& particles, const Contacts& contacts, double dt,
                                           const PeriodicCell& mid, double lambda, PartialsView partials) {
  GatherAndKickKernel k;
  k.set_step(particles, dt, lambda, mid);
  k.mid = mid;
  k.fp = contacts.pair_force();
  k.rp = contacts.separation();
  k.ti = contacts.torque_on_first();
  k.tj = contacts.torque_on_second();
  k.alpha = contacts.dashpot();
  k.first_off = contacts.first_offset();
  k.second_off = contacts.second_offset();
  k.second_pairs = contacts.second_pairs();
  k.state = contacts.state();
  k.partials = partials;
  return k;
}

RemoveVelocityKernel remove_velocity_kernel(const Particles& particles, double ux, double uy) {
  return RemoveVelocityKernel{particles.size(), ux, uy, particles.velocity()};
}

void remove_velocity(const Particles& particles, double ux, double uy) {
  launch_chunks("cohdem::remove_drift", remove_velocity_kernel(particles, ux, uy), chunk_count(particles.size()));
}

void kick_and_drift(const Particles& particles, double dt, const PeriodicCell& mid, const PeriodicCell& after,
                    Vec2View s_ref, double lambda, PartialsView partials) {
  launch_chunks("cohdem::kick_and_drift", kick_and_drift_kernel(particles, dt, mid, after, s_ref, lambda, partials),
                chunk_count(particles.size()));
}

void gather_and_kick(const Particles& particles, const Contacts& contacts, double dt, const PeriodicCell& mid,
                     double lambda, PartialsView partials) {
  launch_chunks("cohdem::gather_and_kick", gather_and_kick_kernel(particles, contacts, dt, mid, lambda, partials),
                chunk_count(particles.size()));
}

}  // namespace cohdem
