#pragma once
// The rectangular periodic cell as a trivially copyable value: lengths and strain rates.
#include <Kokkos_Core.hpp>
#include "device_math.hpp"
#include "lanes.hpp"  // the dm:: overloads for Lanes, found where the templates are defined

namespace cohdem {

struct PeriodicCell {
  double length[2] = {1.0, 1.0};
  double strain_rate[2] = {0.0, 0.0};  // dL_a/dt / L_a

  KOKKOS_INLINE_FUNCTION double area() const { return length[0] * length[1]; }

  // Nearest-image wrap of a reduced separation of two points of [0, 1) into [-1/2, 1/2).
  // Comparisons, not floor(): floor is a library call on baseline x86-64 and dominated the
  // pair kernel. R is double, or Lanes for eight pairs (lanes.hpp).
  template <class R>
  KOKKOS_INLINE_FUNCTION static R wrap_reduced(R ds) {
    ds = dm::select(ds >= 0.5, ds - 1.0, ds);
    return dm::select(ds < -0.5, ds + 1.0, ds);
  }

  // Real separation r_j - r_i from reduced positions (nearest image).
  template <class R>
  KOKKOS_INLINE_FUNCTION void separation(R sxi, R syi, R sxj, R syj, R& rx, R& ry) const {
    rx = length[0] * wrap_reduced(sxj - sxi);
    ry = length[1] * wrap_reduced(syj - syi);
  }

  // Velocity of the affine flow at separation r: (dL/dt L^-1) r.
  template <class R>
  KOKKOS_INLINE_FUNCTION void affine_velocity(R rx, R ry, R& ux, R& uy) const {
    ux = strain_rate[0] * rx;
    uy = strain_rate[1] * ry;
  }
};

// Reduced coordinate folded back into [0, 1) (any finite value).
KOKKOS_INLINE_FUNCTION double fold_reduced(double s) {
  if (s < 0.0 || s >= 1.0) s -= dm::floor(s);  // rare: a disk crossed the cell boundary
  return s < 1.0 ? s : 0.0;
}

}  // namespace cohdem
