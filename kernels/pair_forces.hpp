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
  ScalarView omega, d;
  IndexView pi, pj;
  ScalarView f_t, gamma, f_n, torque_i, torque_j, alpha, alpha_t, alpha_r;
  Vec2View f_pair, r_pair;
  StateView state;
  PartialsView partials;
  int n_pairs;

  KOKKOS_INLINE_FUNCTION void operator()(int chunk) const {
    const int begin = chunk * kChunk, end = dm::min(n_pairs, begin + kChunk);
    int interacting = 0, touching = 0;
    if (law.extra_dashpots()) {
      evaluate<true>(begin, end, interacting, touching);
    } else {
      evaluate<false>(begin, end, interacting, touching);
    }
    partials(chunk, kInteracting) = interacting;
    partials(chunk, kTouching) = touching;
  }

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

  // Pairs out of reach leave early (most candidate pairs of a loose state). For the others the
  // contact and distant cases are chosen by selects, not branches. (A branch-free loop that the
  // compiler vectorizes, measured, was no faster: docs/PERFORMANCE.md.)
  template <bool Dashpots>
  KOKKOS_INLINE_FUNCTION void evaluate(int begin, int end, int& interacting_out, int& touching_out) const {
    int interacting = 0, touching = 0;
    for (int p = begin; p < end; ++p) {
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
      const bool in_contact = h < 0.0;
      double ux, uy;
      cell.affine_velocity(rx, ry, ux, uy);
      // Contact-point velocity of j relative to i over the step (half-step velocities).
      const double vrx = v(j, 0) - v(i, 0) + ux, vry = v(j, 1) - v(i, 1) + uy;
      const double slip = (vrx * tx + vry * ty) - (omega(i) * ri + omega(j) * rj);
      const double spin = omega(i) - omega(j);
      // Normal rate at the end of the step, for the dashpot.
      const double h_rate = (v_pred(j, 0) - v_pred(i, 0) + ux) * nx + (v_pred(j, 1) - v_pred(i, 1) + uy) * ny;
      const double fne = law.elastic(h);
      // A distant pair (h >= 0) has fne = 0 and no dashpot: its normal force is the attraction.
      const double fn = fne + law.attraction(h) + law.viscous(h, h_rate, alpha(p));
      bool sliding, rolling_limit;
      const double ft_spring = law.tangential(f_t(p), slip * dt, fne, &sliding);
      const double g_spring = law.rolling_moment(gamma(p), spin * dt, fne, &rolling_limit);
      double ft = in_contact ? ft_spring : 0.0;  // the history holds the spring part only
      const double g = in_contact ? g_spring : 0.0;
      f_t(p) = ft;
      gamma(p) = g;
      double g_viscous = 0.0;
      if (Dashpots) {
        ft += in_contact && !sliding ? -(alpha_t(p) * slip) : 0.0;
        g_viscous = in_contact && !rolling_limit ? -(alpha_r(p) * spin) : 0.0;
      }
      f_n(p) = fn;
      f_pair(p, 0) = fn * nx + ft * tx;  // on j from i
      f_pair(p, 1) = fn * ny + ft * ty;
      torque_i(p) = -ri * ft + g + g_viscous;
      torque_j(p) = -rj * ft - g - g_viscous;
      r_pair(p, 0) = rx;
      r_pair(p, 1) = ry;
      const int contact_state = kContact | (sliding ? kSliding : 0) | (Law::rolling && rolling_limit ? kRollingLimit : 0);
      state(p) = static_cast<unsigned char>(in_contact ? contact_state : kDistant);
      ++interacting;
      touching += in_contact ? 1 : 0;
    }
    interacting_out = interacting;
    touching_out = touching;
  }
};

}  // namespace cohdem
