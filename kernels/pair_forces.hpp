#pragma once
// The contact kernel: one pass over the candidate pairs that evaluates the contact law, updates
// the history and writes per-pair forces, torques and separations, plus chunk pair counts.
#include "chunk_sums.hpp"
#include "contact_law.hpp"
#include "contacts.hpp"
#include "particles.hpp"
#include "periodic_cell.hpp"

namespace cohdem {

// Evaluates all pairs at the current positions. `dt` scales the tangential and rolling
// increments (the half-step velocities times dt are the displacements of the step); dt = 0
// evaluates without updating the history.
void compute_pair_forces(const ContactParams& params, const Particles& particles, Contacts& contacts,
                         const PeriodicCell& cell, double dt, PartialsView pair_partials);

// Fills the per-pair constants (dashpot coefficients) after a neighbor build.
void compute_pair_constants(const ContactParams& params, const Particles& particles, Contacts& contacts);

template <class Law>
struct PairForceKernel {
  Law law;
  PeriodicCell cell;
  double dt;
  Vec2View s, v, v_pred;
  ScalarView omega, d, m, inertia;
  IndexView pi, pj;
  ScalarView f_t, gamma, f_n, torque_i, torque_j, alpha;
  Vec2View f_pair, r_pair;
  StateView state;
  PartialsView partials;
  int n_pairs;

  KOKKOS_INLINE_FUNCTION void clear(int p) const {
    f_t(p) = 0.0;
    gamma(p) = 0.0;
    f_n(p) = 0.0;
    f_pair(p, 0) = 0.0;
    f_pair(p, 1) = 0.0;
    r_pair(p, 0) = 0.0;
    r_pair(p, 1) = 0.0;
    torque_i(p) = 0.0;
    torque_j(p) = 0.0;
    state(p) = kNoInteraction;
  }

  KOKKOS_INLINE_FUNCTION void operator()(int chunk) const {
    double interacting = 0.0, touching = 0.0;
    const int end = dm::min(n_pairs, (chunk + 1) * kChunk);
    for (int p = chunk * kChunk; p < end; ++p) {
      const int i = pi(p), j = pj(p);
      double rx, ry;
      cell.separation(s(i, 0), s(i, 1), s(j, 0), s(j, 1), rx, ry);
      const double ri = 0.5 * d(i), rj = 0.5 * d(j);
      const double reach = ri + rj + law.range();
      const double r2 = rx * rx + ry * ry;
      if (r2 >= reach * reach) {
        clear(p);
        continue;
      }
      const double dist = dm::sqrt(r2);
      const double inv_dist = 1.0 / dist;
      const double nx = rx * inv_dist, ny = ry * inv_dist;  // from i to j
      const double tx = -ny, ty = nx;
      const double h = dist - ri - rj;
      double fn, ft = 0.0, ft_viscous = 0.0, g = 0.0, g_viscous = 0.0;
      unsigned char st;
      if (h >= 0.0) {  // distant attractive pair: normal force only, history dropped
        fn = law.attraction(h);
        st = kDistant;
      } else {
        double ux, uy;
        cell.affine_velocity(rx, ry, ux, uy);
        // Contact-point velocity of j relative to i over the step (half-step velocities).
        const double vrx = v(j, 0) - v(i, 0) + ux, vry = v(j, 1) - v(i, 1) + uy;
        const double slip = (vrx * tx + vry * ty) - (omega(i) * ri + omega(j) * rj);
        // Normal rate at the end of the step, for the dashpot.
        const double h_rate = (v_pred(j, 0) - v_pred(i, 0) + ux) * nx + (v_pred(j, 1) - v_pred(i, 1) + uy) * ny;
        const double fne = law.elastic(h);
        fn = fne + law.attraction(h) + law.viscous(h, h_rate, alpha(p));
        bool sliding, rolling_limit;
        ft = law.tangential(f_t(p), slip * dt, fne, &sliding);
        if (!sliding) ft_viscous = law.tangential_viscous(slip, m(i), m(j));
        g = law.rolling_moment(gamma(p), (omega(i) - omega(j)) * dt, fne, &rolling_limit);
        if (Law::rolling && !rolling_limit) g_viscous = law.rolling_viscous(omega(i) - omega(j), inertia(i), inertia(j));
        st = kContact | (sliding ? kSliding : 0) | (rolling_limit ? kRollingLimit : 0);
        touching += 1.0;
      }
      interacting += 1.0;
      f_t(p) = ft;  // the history holds the spring part only
      ft += ft_viscous;
      const double fx = fn * nx + ft * tx, fy = fn * ny + ft * ty;  // on j from i
      gamma(p) = g;
      f_n(p) = fn;
      f_pair(p, 0) = fx;
      f_pair(p, 1) = fy;
      torque_i(p) = -ri * ft + g + g_viscous;
      torque_j(p) = -rj * ft - g - g_viscous;
      state(p) = st;
      r_pair(p, 0) = rx;
      r_pair(p, 1) = ry;
    }
    partials(chunk, kInteracting) = interacting;
    partials(chunk, kTouching) = touching;
  }
};

}  // namespace cohdem
