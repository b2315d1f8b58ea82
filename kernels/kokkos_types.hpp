#pragma once
// Execution and memory spaces of the engine, and the View types the kernels share.
#include <Kokkos_Core.hpp>

namespace cohdem {

using ExecSpace = Kokkos::DefaultExecutionSpace;
using MemSpace = ExecSpace::memory_space;

using Vec2View = Kokkos::View<double* [2], MemSpace>;
using ScalarView = Kokkos::View<double*, MemSpace>;
using IndexView = Kokkos::View<int*, MemSpace>;
using StateView = Kokkos::View<unsigned char*, MemSpace>;

// Sums are taken per fixed-size chunk, each chunk in a fixed order, so that results do not depend
// on the number of threads (see docs/ARCHITECTURE.md, "Determinism").
#if defined(KOKKOS_ENABLE_CUDA)
constexpr int kChunk = 8;
#else
constexpr int kChunk = 128;
#endif

KOKKOS_INLINE_FUNCTION int chunk_count(int n) { return (n + kChunk - 1) / kChunk; }

}  // namespace cohdem
