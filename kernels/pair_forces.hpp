#pragma once
// The contact kernel: one pass over the candidate pairs, a chunk of first disks at a time, that
// evaluates the contact law, updates the history, writes the per-pair force and torque on the
// second disk, and sums each first disk's own row (its reactions) directly into its force and
// torque. The second-index rows are added afterwards by gather_and_kick.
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
  Vec2View s, v, v_pred, force;
  ScalarView omega, d, m, inertia, torque;
  IndexView first_offset, pj;
  ScalarView f_t, gamma, f_n, torque_j, alpha;
  Vec2View f_pair;
  StateView state, row_state;
  PartialsView partials;
  int n_particles;

  KOKKOS_INLINE_FUNCTION void clear(int p) const {
    f_t(p) = 0.0;
    gamma(p) = 0.0;
    f_n(p) = 0.0;
    f_pair(p, 0) = 0.0;
    f_pair(p, 1) = 0.0;
    torque_j(p) = 0.0;
    state(p) = kNoInteraction;
  }

  // Pair sums run over chunks of first disks in pair order: they do not depend on which
  // non-interacting pairs the Verlet list happens to hold (those add nothing), so a restart that
  // rebuilds the list at another step gives the same bits.
  KOKKOS_INLINE_FUNCTION void operator()(int chunk) const {
    double interacting = 0.0, touching = 0.0, wxx = 0.0, wxy = 0.0, wyx = 0.0, wyy = 0.0;
    const int stop = dm::min(n_particles, (chunk + 1) * kChunk);
    for (int i = chunk * kChunk; i < stop; ++i) {
      const double sxi = s(i, 0), syi = s(i, 1), ri = 0.5 * d(i);
      const double vxi = v(i, 0), vyi = v(i, 1), pxi = v_pred(i, 0), pyi = v_pred(i, 1);
      const double wi = omega(i), mi = m(i), ii = inertia(i);
      double fxi = 0.0, fyi = 0.0, ti = 0.0;
      unsigned char row = kNoInteraction;
      const int row_end = first_offset(i + 1);
      for (int p = first_offset(i); p < row_end; ++p) {
        const int j = pj(p);
        double rx, ry;
        cell.separation(sxi, syi, s(j, 0), s(j, 1), rx, ry);
        const double rj = 0.5 * d(j);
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
          const double vrx = v(j, 0) - vxi + ux, vry = v(j, 1) - vyi + uy;
          const double wj = omega(j);
          const double slip = (vrx * tx + vry * ty) - (wi * ri + wj * rj);
          // Normal rate at the end of the step, for the dashpot.
          const double h_rate = (v_pred(j, 0) - pxi + ux) * nx + (v_pred(j, 1) - pyi + uy) * ny;
          const double fne = law.elastic(h);
          fn = fne + law.attraction(h) + law.viscous(h, h_rate, alpha(p));
          bool sliding, rolling_limit;
          ft = law.tangential(f_t(p), slip * dt, fne, &sliding);
          if (!sliding) ft_viscous = law.tangential_viscous(slip, mi, m(j));
          g = law.rolling_moment(gamma(p), (wi - wj) * dt, fne, &rolling_limit);
          if (Law::rolling && !rolling_limit) g_viscous = law.rolling_viscous(wi - wj, ii, inertia(j));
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
        torque_j(p) = -rj * ft - g - g_viscous;
        state(p) = st;
        fxi -= fx;
        fyi -= fy;
        ti += -ri * ft + g + g_viscous;
        row |= st;
        wxx += fx * rx;
        wxy += fx * ry;
        wyx += fy * rx;
        wyy += fy * ry;
      }
      force(i, 0) = fxi;
      force(i, 1) = fyi;
      torque(i) = ti;
      row_state(i) = row;
    }
    partials(chunk, kInteracting) = interacting;
    partials(chunk, kTouching) = touching;
    partials(chunk, kVirialXX) = wxx;
    partials(chunk, kVirialXY) = wxy;
    partials(chunk, kVirialYX) = wyx;
    partials(chunk, kVirialYY) = wyy;
  }
};

}  // namespace cohdem
