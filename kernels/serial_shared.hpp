#pragma once
// Serial arithmetic of a step that the device-wide path runs on the host and the team path
// (team_steps.hpp) runs inside its kernel: the cell's motion, the neighbor-list rebuild test.
// On CPU backends each is one out-of-line function that both paths call, so that both run the
// same instructions and round alike (the compiler cannot fuse a multiply-add in one caller and
// not in the other). On CUDA each is inline, compiled for the host and the device apart: the two
// paths of a CUDA build are not bitwise alike (docs/ARCHITECTURE.md, "Determinism").
#include <Kokkos_Core.hpp>

#if defined(KOKKOS_ENABLE_CUDA)
#define COHDEM_SERIAL_INLINE 1
#define COHDEM_SERIAL KOKKOS_INLINE_FUNCTION
#else
// Never inlined: one body, whichever path calls it.
#define COHDEM_SERIAL __attribute__((noinline))
#endif
