#pragma once
// The periodic cell as a trivially copyable value: the matrix h = [[L1, tilt], [0, L2]] whose
// columns are the cell's edges (a rectangle when tilt = 0, a parallelogram sheared along x
// otherwise), and the velocity gradient of its affine flow, dh/dt h^-1 = [[e1, shear], [0, e2]].
// Positions are reduced, s = h^-1 r in [0, 1)^2.
#include <Kokkos_Core.hpp>
#include "device_math.hpp"
#include "lanes.hpp"  // the dm:: overloads for Lanes, found where the templates are defined

namespace cohdem {

struct PeriodicCell {
  double length[2] = {1.0, 1.0};
  double strain_rate[2] = {0.0, 0.0};  // dL_a/dt / L_a
  // h_12: the x offset of the image one edge up. A rectangular cell has tilt = shear_rate = 0,
  // and every expression below then gives the rectangular cell's values bit for bit (each tilt
  // or shear term adds an exact zero). Kept within +-L1/2 by re-mapping (host/dynamics).
  double tilt = 0.0;
  double shear_rate = 0.0;  // (dh/dt h^-1)_12 = d u_x / d y of the affine flow

  KOKKOS_INLINE_FUNCTION double area() const { return length[0] * length[1]; }

  // The distance between the cell's opposite faces: across the slanted faces (x) and across the
  // horizontal ones (y). The neighbor grid and the nearest-image convention need both above
  // twice the cutoff.
  KOKKOS_INLINE_FUNCTION double width(int axis) const {
    return axis == 0 ? length[0] / dm::sqrt(1.0 + (tilt / length[1]) * (tilt / length[1])) : length[1];
  }

  // Nearest-image wrap of a reduced separation of two points of [0, 1) into [-1/2, 1/2).
  // Comparisons, not floor(): floor is a library call on baseline x86-64 and dominated the
  // pair kernel. R is double, or Lanes for eight pairs (lanes.hpp).
  template <class R>
  KOKKOS_INLINE_FUNCTION static R wrap_reduced(R ds) {
    ds = dm::select(ds >= 0.5, ds - 1.0, ds);
    return dm::select(ds < -0.5, ds + 1.0, ds);
  }

  // Real separation h ds from a reduced one, each component wrapped: the nearest image of every
  // pair closer than half the smaller width.
  template <class R>
  KOKKOS_INLINE_FUNCTION void real_of_reduced(R dsx, R dsy, R& rx, R& ry) const {
    const R wy = wrap_reduced(dsy);
    rx = length[0] * wrap_reduced(dsx) + tilt * wy;
    ry = length[1] * wy;
  }

  // Real separation r_j - r_i from reduced positions (nearest image).
  template <class R>
  KOKKOS_INLINE_FUNCTION void separation(R sxi, R syi, R sxj, R syj, R& rx, R& ry) const {
    real_of_reduced(sxj - sxi, syj - syi, rx, ry);
  }

  // A relative velocity (vx, vy) plus that of the affine flow at separation r, (dh/dt h^-1) r.
  // The shear term comes last, so that a rectangular cell's sums round as they always have
  // (a multiply-add into the relative velocity, then an exact zero).
  template <class R>
  KOKKOS_INLINE_FUNCTION void add_affine_velocity(R rx, R ry, R& vx, R& vy) const {
    vx = vx + strain_rate[0] * rx;
    vx = vx + shear_rate * ry;
    vy = vy + strain_rate[1] * ry;
  }

  // The rates of `other` (the strain rates of a step, on this cell's shape).
  KOKKOS_INLINE_FUNCTION void take_rates_of(const PeriodicCell& other) {
    strain_rate[0] = other.strain_rate[0];
    strain_rate[1] = other.strain_rate[1];
    shear_rate = other.shear_rate;
  }
};

// Reduced coordinate folded back into [0, 1) (any finite value).
KOKKOS_INLINE_FUNCTION double fold_reduced(double s) {
  if (s < 0.0 || s >= 1.0) s -= dm::floor(s);  // rare: a disk crossed the cell boundary
  return s < 1.0 ? s : 0.0;
}

}  // namespace cohdem
