#pragma once
// Math helpers callable on the host and on the device, the same for Kokkos 3.4 and 4.x (whose
// math functions live in different namespaces).
#include <math.h>
#include <Kokkos_Core.hpp>

namespace cohdem::dm {

KOKKOS_INLINE_FUNCTION double sqrt(double x) { return ::sqrt(x); }
KOKKOS_INLINE_FUNCTION double floor(double x) { return ::floor(x); }
KOKKOS_INLINE_FUNCTION double abs(double x) { return ::fabs(x); }
KOKKOS_INLINE_FUNCTION double copysign(double x, double s) { return ::copysign(x, s); }
// c ? a : b, spelled so that the contact law reads the same for one pair (bool) and for a
// vector of pairs (lanes.hpp).
template <class T>
KOKKOS_INLINE_FUNCTION T select(bool c, T a, T b) {
  return c ? a : b;
}
template <class T>
KOKKOS_INLINE_FUNCTION T min(T a, T b) {
  return b < a ? b : a;
}
template <class T>
KOKKOS_INLINE_FUNCTION T max(T a, T b) {
  return a < b ? b : a;
}

}  // namespace cohdem::dm
