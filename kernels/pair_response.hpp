#pragma once
// The contact law applied to candidate pairs: from the geometry of a pair, the kinematics of its
// two disks and its history, the forces, torques and new history. Written once for R = double
// (one pair, Mask = bool) and R = Lanes (eight pairs, Mask = LaneMask, lanes.hpp), so that the
// scalar kernel and the AVX-512 one share the physics.
#include "contact_law.hpp"
#include "periodic_cell.hpp"

namespace cohdem {

// What the pair kernel reads of a disk (one row of Particles::kinematics()).
template <class R>
struct DiskKinematics {
  R sx, sy;    // reduced position
  R vx, vy;    // half-step velocity relative to the affine flow
  R pvx, pvy;  // velocity predicted at the end of the step, seen by the normal dashpot
  R omega;     // half-step angular velocity
  R radius;
};

template <class R>
struct PairGeometry {
  R rx, ry;  // r_j - r_i, nearest image
  R r2;      // |r|^2
  R reach;   // largest center distance that interacts
};

template <class Law, class R>
KOKKOS_INLINE_FUNCTION PairGeometry<R> pair_geometry(const Law& law, const PeriodicCell& cell,
                                                     const DiskKinematics<R>& a, const DiskKinematics<R>& b) {
  PairGeometry<R> g;
  cell.separation(a.sx, a.sy, b.sx, b.sy, g.rx, g.ry);
  g.reach = a.radius + b.radius + law.range();
  g.r2 = g.rx * g.rx + g.ry * g.ry;
  return g;
}

// The history the law reads: spring parts of the tangential force and rolling moment, and the
// dashpot coefficients of the pair.
template <class R>
struct PairHistory {
  R f_t, gamma;
  R alpha, alpha_t, alpha_r;
};

template <class R, class Mask>
struct PairResponse {
  R f_t, gamma;  // new history (spring parts; zero out of contact)
  R f_n;         // static normal force F_N^e + F_N^a (no dashpot), compression positive
  R fx, fy;      // force on j from i
  R torque_i, torque_j;
  Mask contact, sliding, rolling_limit;
};

// The law for a pair within reach (r2 < reach^2). Contact and distant cases are selects, not
// branches. `dt` scales the increments of the history (0: evaluation without update).
template <bool Dashpots, class Law, class R, class Mask = decltype(R() < R())>
KOKKOS_INLINE_FUNCTION PairResponse<R, Mask> respond(const Law& law, const PeriodicCell& cell, double dt,
                                                     const PairGeometry<R>& g, const DiskKinematics<R>& a,
                                                     const DiskKinematics<R>& b, const PairHistory<R>& old) {
  const R dist = dm::sqrt(g.r2);
  const R inv_dist = R(1.0) / dist;
  const R nx = g.rx * inv_dist, ny = g.ry * inv_dist;  // from i to j
  const R tx = -ny, ty = nx;
  const R h = dist - a.radius - b.radius;
  const Mask contact = h < 0.0;
  // Contact-point velocity of j relative to i over the step (half-step velocities).
  R vrx = b.vx - a.vx, vry = b.vy - a.vy;
  cell.add_affine_velocity(g.rx, g.ry, vrx, vry);
  const R slip = (vrx * tx + vry * ty) - (a.omega * a.radius + b.omega * b.radius);
  const R spin = a.omega - b.omega;
  // Normal rate at the end of the step, for the dashpot.
  R pvrx = b.pvx - a.pvx, pvry = b.pvy - a.pvy;
  cell.add_affine_velocity(g.rx, g.ry, pvrx, pvry);
  const R h_rate = pvrx * nx + pvry * ny;
  const R fne = law.elastic(h);
  // A distant pair (h >= 0) has fne = 0 and no dashpot: its normal force is the attraction.
  const R fn_static = fne + law.attraction(h);
  const R fn = fn_static + law.viscous(h, h_rate, old.alpha);
  PairResponse<R, Mask> out;
  const R ft_spring = law.tangential(old.f_t, slip * dt, fne, &out.sliding);
  const R g_spring = law.rolling_moment(old.gamma, spin * dt, fne, &out.rolling_limit);
  R ft = dm::select(contact, ft_spring, R(0.0));  // the history holds the spring part only
  const R gm = dm::select(contact, g_spring, R(0.0));
  out.f_t = ft;
  out.gamma = gm;
  R g_viscous = 0.0;
  if (Dashpots) {
    ft = ft + dm::select(contact & !out.sliding, -(old.alpha_t * slip), R(0.0));
    g_viscous = dm::select(contact & !out.rolling_limit, -(old.alpha_r * spin), R(0.0));
  }
  out.f_n = fn_static;  // what balance means (MODEL.md section 5); the dashpot is in fx, fy only
  out.fx = fn * nx + ft * tx;
  out.fy = fn * ny + ft * ty;
  out.torque_i = -a.radius * ft + gm + g_viscous;
  out.torque_j = -b.radius * ft - gm - g_viscous;
  out.contact = contact;
  return out;
}

}  // namespace cohdem
