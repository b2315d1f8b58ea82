#pragma once
// The determinism probe's digest of the disks: FNV-1a over the bytes of every column that the
// dynamics writes (kEvolving in kernels/disk_fields.hpp), in the table's order. The others never
// change, so two runs cannot differ there.
#include <cstdint>
#include <cstring>

#include "kernels/snapshot.hpp"

namespace cohdem::test {

inline std::uint64_t digest(const ParticleSnapshot& s) {
  std::uint64_t h = 1469598103934665603ull;
  ParticleSnapshot::for_each_column([&](const auto& column) {
    if (!column.has(kEvolving)) return;
    for (const auto x : s.*column.values) {
      unsigned char b[sizeof x];
      std::memcpy(b, &x, sizeof x);
      for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
    }
  });
  return h;
}

}  // namespace cohdem::test
