#pragma once
// The bodies of the integration kernels of integrator.hpp, visible wherever a batch launches them.
#include "integrator.hpp"

namespace cohdem {

// The acceleration of a disk's velocity relative to the affine flow, m dv/dt = F - m (L v) with
// L = dh/dt h^-1 (periodic_cell.hpp); the shear term is an exact zero in a rectangular cell.
KOKKOS_INLINE_FUNCTION double relative_acceleration(const PeriodicCell& cell, int axis, double force_over_m, double vx,
                                                    double vy) {
  return axis == 0 ? force_over_m - cell.strain_rate[0] * vx - cell.shear_rate * vy
                   : force_over_m - cell.strain_rate[1] * vy;
}

template <bool Damped, bool Sheared>
KOKKOS_INLINE_FUNCTION void KickAndDriftKernel::run(int chunk) const {
  using C = KinematicsColumn;
  const double half = 0.5 * dt;
  const double dt_over_l[2] = {dt / mid.length[0], dt / mid.length[1]};
  // ds = h^-1 v dt: in a sheared cell the y velocity moves the reduced x too.
  const double tilt_drift = Sheared ? -mid.tilt / mid.length[1] * dt_over_l[0] : 0.0;
  double max_d2 = 0.0;
  const int stop = dm::min(n, (chunk + 1) * kChunk);
  for (int k = chunk * kChunk; k < stop; ++k) {
    const double inv_m = 1.0 / m(k);
    if constexpr (!Sheared) {
      for (int a = 0; a < 2; ++a) {
        const double acc = kick_force<Damped>(f(k, a), v(k, a), lambda) * inv_m - mid.strain_rate[a] * v(k, a);
        const double vh = v(k, a) + half * acc;
        v(k, a) = vh;
        const double sa = fold_reduced(s(k, a) + vh * dt_over_l[a]);
        s(k, a) = sa;
        kin(k, C::kSx + a) = sa;
        kin(k, C::kVx + a) = vh;
        kin(k, C::kPredictedVx + a) = vh + half * acc;
      }
    } else {
      const double v0[2] = {v(k, 0), v(k, 1)};
      double vh[2], acc[2];
      for (int a = 0; a < 2; ++a) {
        acc[a] = relative_acceleration(mid, a, kick_force<Damped>(f(k, a), v0[a], lambda) * inv_m, v0[0], v0[1]);
        vh[a] = v0[a] + half * acc[a];
      }
      for (int a = 0; a < 2; ++a) {
        v(k, a) = vh[a];
        double moved = s(k, a) + vh[a] * dt_over_l[a];
        if (a == 0) moved += vh[1] * tilt_drift;
        const double sa = fold_reduced(moved);
        s(k, a) = sa;
        kin(k, C::kSx + a) = sa;
        kin(k, C::kVx + a) = vh[a];
        kin(k, C::kPredictedVx + a) = vh[a] + half * acc[a];
      }
    }
    const double wh = omega(k) + half * kick_force<Damped>(torque(k), omega(k), lambda) / inertia(k);
    omega(k) = wh;
    theta(k) += dt * wh;
    kin(k, C::kOmega) = wh;
    double dx, dy;
    if constexpr (Sheared) {
      after.real_of_reduced(s(k, 0) - s_ref(k, 0), s(k, 1) - s_ref(k, 1), dx, dy);
    } else {
      dx = after.length[0] * PeriodicCell::wrap_reduced(s(k, 0) - s_ref(k, 0));
      dy = after.length[1] * PeriodicCell::wrap_reduced(s(k, 1) - s_ref(k, 1));
    }
    max_d2 = dm::max(max_d2, dx * dx + dy * dy);
  }
  partials(chunk, kMaxDisplacement2) = max_d2;
}

template <bool Damped, bool Sheared>
KOKKOS_INLINE_FUNCTION void GatherAndKickKernel::run(int chunk) const {
  const double half = 0.5 * dt;
  double ke_t = 0.0, ke_r = 0.0, free_r = 0.0, max_f2 = 0.0, max_t = 0.0, px = 0.0, py = 0.0, mass = 0.0;
  double wxx = 0.0, wxy = 0.0, wyx = 0.0, wyy = 0.0;
  double vxx = 0.0, vxy = 0.0, vyy = 0.0, vxx_shear = 0.0, vyy_shear = 0.0;
  const int stop = dm::min(n, (chunk + 1) * kChunk);
  for (int k = chunk * kChunk; k < stop; ++k) {
    double fx = 0.0, fy = 0.0, t = 0.0;
    int interacting = 0;
    for (int q = second_off(k); q < second_off(k + 1); ++q) {  // k is j: force on j
      const int p = second_pairs(q);
      fx += fp(p, 0);
      fy += fp(p, 1);
      t += tj(p);
      interacting |= state(p);
    }
    for (int p = first_off(k); p < first_off(k + 1); ++p) {  // k is i: reaction
      fx -= fp(p, 0);
      fy -= fp(p, 1);
      t += ti(p);
      interacting |= state(p);
      wxx += fp(p, 0) * rp(p, 0);  // each pair's virial counted once, at its first disk
      wxy += fp(p, 0) * rp(p, 1);
      wyx += fp(p, 1) * rp(p, 0);
      wyy += fp(p, 1) * rp(p, 1);
      if (state(p) & kContact) {  // the dashpot's share of d(virial)/d(strain rate)
        const double rx2 = rp(p, 0) * rp(p, 0), ry2 = rp(p, 1) * rp(p, 1);
        const double w = alpha(p) / (rx2 + ry2);
        vxx += w * rx2 * rx2;
        vxy += w * rx2 * ry2;
        vyy += w * ry2 * ry2;
        const double rxy = rp(p, 0) * rp(p, 1);
        vxx_shear += w * rx2 * rxy;
        vyy_shear += w * rxy * ry2;
      }
    }
    f(k, 0) = fx;
    f(k, 1) = fy;
    torque(k) = t;
    const double inv_m = 1.0 / m(k);
    // The kick of relative_acceleration, the shear term subtracted on its own.
    const double v0x = v(k, 0), v0y = v(k, 1);
    double vx = v0x + half * (kick_force<Damped>(fx, v0x, lambda) * inv_m - mid.strain_rate[0] * v0x);
    if constexpr (Sheared) vx -= (half * mid.shear_rate) * v0y;
    const double vy = v0y + half * (kick_force<Damped>(fy, v0y, lambda) * inv_m - mid.strain_rate[1] * v0y);
    const double w = omega(k) + half * kick_force<Damped>(t, omega(k), lambda) / inertia(k);
    v(k, 0) = vx;
    v(k, 1) = vy;
    omega(k) = w;
    ke_t += 0.5 * m(k) * (vx * vx + vy * vy);
    px += m(k) * vx;
    py += m(k) * vy;
    mass += m(k);
    ke_r += 0.5 * inertia(k) * w * w;
    if (!interacting) free_r += 0.5 * inertia(k) * w * w;
    max_f2 = dm::max(max_f2, fx * fx + fy * fy);
    max_t = dm::max(max_t, dm::abs(t));
  }
  partials(chunk, kKineticTranslation) = ke_t;
  partials(chunk, kKineticRotation) = ke_r;
  partials(chunk, kFreeRotation) = free_r;
  partials(chunk, kVirialXX) = wxx;
  partials(chunk, kVirialXY) = wxy;
  partials(chunk, kVirialYX) = wyx;
  partials(chunk, kVirialYY) = wyy;
  partials(chunk, kViscousXX) = vxx;
  partials(chunk, kViscousXY) = vxy;
  partials(chunk, kViscousYY) = vyy;
  partials(chunk, kViscousXXShear) = vxx_shear;
  partials(chunk, kViscousYYShear) = vyy_shear;
  partials(chunk, kMaxForce2) = max_f2;
  partials(chunk, kMaxTorque) = max_t;
  partials(chunk, kMomentumX) = px;
  partials(chunk, kMomentumY) = py;
  partials(chunk, kMass) = mass;
}

}  // namespace cohdem
