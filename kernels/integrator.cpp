#include "integrator.hpp"

namespace cohdem {

void kick_and_drift(const Particles& particles, double dt, const PeriodicCell& mid,
                    const PeriodicCell& after, Vec2View s_ref, PartialsView partials) {
  const int n = particles.size();
  Vec2View s = particles.reduced_position(), v = particles.velocity(), vp = particles.predicted_velocity();
  Vec2View f = particles.force();
  ScalarView theta = particles.rotation(), omega = particles.angular_velocity();
  ScalarView m = particles.mass(), inertia = particles.inertia(), torque = particles.torque();
  const double half = 0.5 * dt;
  const PeriodicCell c = mid, end = after;
  const double dt_over_l[2] = {dt / mid.length[0], dt / mid.length[1]};
  Kokkos::parallel_for(
      "cohdem::kick_and_drift", Kokkos::RangePolicy<ExecSpace>(0, chunk_count(n)), KOKKOS_LAMBDA(int chunk) {
        double max_d2 = 0.0;
        const int stop = dm::min(n, (chunk + 1) * kChunk);
        for (int k = chunk * kChunk; k < stop; ++k) {
          const double inv_m = 1.0 / m(k);
          for (int a = 0; a < 2; ++a) {
            const double acc = f(k, a) * inv_m - c.strain_rate[a] * v(k, a);
            const double vh = v(k, a) + half * acc;
            v(k, a) = vh;
            vp(k, a) = vh + half * acc;
            s(k, a) = fold_reduced(s(k, a) + vh * dt_over_l[a]);
          }
          const double wh = omega(k) + half * torque(k) / inertia(k);
          omega(k) = wh;
          theta(k) += dt * wh;
          const double dx = end.length[0] * PeriodicCell::wrap_reduced(s(k, 0) - s_ref(k, 0));
          const double dy = end.length[1] * PeriodicCell::wrap_reduced(s(k, 1) - s_ref(k, 1));
          max_d2 = dm::max(max_d2, dx * dx + dy * dy);
        }
        partials(chunk, kMaxDisplacement2) = max_d2;
      });
}

void gather_and_kick(const Particles& particles, const Contacts& contacts, double dt,
                     const PeriodicCell& mid, PartialsView partials) {
  const int n = particles.size();
  Vec2View v = particles.velocity(), f = particles.force();
  ScalarView omega = particles.angular_velocity(), torque = particles.torque();
  ScalarView m = particles.mass(), inertia = particles.inertia();
  IndexView second_off = contacts.second_offset(), second_pairs = contacts.second_pairs();
  Vec2View fp = contacts.pair_force();
  ScalarView tj = contacts.torque_on_second();
  StateView state = contacts.state(), row_state = contacts.row_state();
  const double half = 0.5 * dt;
  const PeriodicCell c = mid;
  Kokkos::parallel_for(
      "cohdem::gather_and_kick", Kokkos::RangePolicy<ExecSpace>(0, chunk_count(n)), KOKKOS_LAMBDA(int chunk) {
        double ke_t = 0.0, ke_r = 0.0, free_r = 0.0, max_f2 = 0.0, max_t = 0.0;
        const int stop = dm::min(n, (chunk + 1) * kChunk);
        for (int k = chunk * kChunk; k < stop; ++k) {
          // The pair kernel left the sums over k's own row (k as first disk) in f and torque.
          double fx = f(k, 0), fy = f(k, 1), t = torque(k);
          int interacting = row_state(k);
          for (int q = second_off(k); q < second_off(k + 1); ++q) {  // k is j: force on j
            const int p = second_pairs(q);
            fx += fp(p, 0);
            fy += fp(p, 1);
            t += tj(p);
            interacting |= state(p);
          }
          f(k, 0) = fx;
          f(k, 1) = fy;
          torque(k) = t;
          const double inv_m = 1.0 / m(k);
          const double vx = v(k, 0) + half * (fx * inv_m - c.strain_rate[0] * v(k, 0));
          const double vy = v(k, 1) + half * (fy * inv_m - c.strain_rate[1] * v(k, 1));
          const double w = omega(k) + half * t / inertia(k);
          v(k, 0) = vx;
          v(k, 1) = vy;
          omega(k) = w;
          ke_t += 0.5 * m(k) * (vx * vx + vy * vy);
          ke_r += 0.5 * inertia(k) * w * w;
          if (!interacting) free_r += 0.5 * inertia(k) * w * w;
          max_f2 = dm::max(max_f2, fx * fx + fy * fy);
          max_t = dm::max(max_t, dm::abs(t));
        }
        partials(chunk, kKineticTranslation) = ke_t;
        partials(chunk, kKineticRotation) = ke_r;
        partials(chunk, kFreeRotation) = free_r;
        partials(chunk, kMaxForce2) = max_f2;
        partials(chunk, kMaxTorque) = max_t;
      });
}

}  // namespace cohdem
