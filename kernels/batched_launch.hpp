#pragma once
// One kernel launch over the chunks of several samples. Each chunk is handled by its own sample's
// functor, called with the chunk's index within that sample, exactly as a launch of that sample
// alone calls it: a sample's results cannot depend on the samples beside it, nor on their number
// (docs/ARCHITECTURE.md, "Batched samples").
#include <algorithm>
#include <vector>

#include "kokkos_types.hpp"

namespace cohdem {

// Samples per launch: the functors travel by value into the launch (on a GPU, in constant memory).
constexpr int kMaxBatch = 16;

template <class Kernel>
struct BatchedChunks {
  Kernel member[kMaxBatch];
  int first_chunk[kMaxBatch + 1] = {};  // member s has the chunks [first_chunk[s], first_chunk[s + 1])

  KOKKOS_INLINE_FUNCTION void operator()(int chunk) const {
    int s = 0;
    while (chunk >= first_chunk[s + 1]) ++s;
    member[s](chunk - first_chunk[s]);
  }
};

// Runs kernels[k](c) for every chunk c < chunks[k] of every k, kMaxBatch samples per launch. A
// lone sample goes through the same functor type: one compiled body for any batch, so that the
// compiler's contraction of a * b + c into fused multiply-adds, which may differ between two
// inlined copies of a kernel, cannot make a batched sample differ from its run alone.
template <class Kernel>
void launch_batched(const char* label, const Kernel* kernels, const int* chunks, int count) {
  for (int begin = 0; begin < count; begin += kMaxBatch) {
    const int members = std::min(kMaxBatch, count - begin);
    BatchedChunks<Kernel> batch;
    for (int s = 0; s < kMaxBatch; ++s) {
      if (s < members) batch.member[s] = kernels[begin + s];
      batch.first_chunk[s + 1] = batch.first_chunk[s] + (s < members ? chunks[begin + s] : 0);
    }
    if (batch.first_chunk[kMaxBatch] > 0)
      Kokkos::parallel_for(label, Kokkos::RangePolicy<ExecSpace>(0, batch.first_chunk[kMaxBatch]), batch);
  }
}

template <class Kernel>
void launch_batched(const char* label, const std::vector<Kernel>& kernels, const std::vector<int>& chunks) {
  launch_batched(label, kernels.data(), chunks.data(), int(kernels.size()));
}

// One sample's kernel over its chunks.
template <class Kernel>
void launch_chunks(const char* label, const Kernel& kernel, int chunks) {
  launch_batched(label, &kernel, &chunks, 1);
}

}  // namespace cohdem
