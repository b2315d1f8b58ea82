#pragma once
// What a field table (disk_fields.hpp, pair_fields.hpp) says of one host column, for the code that
// lists an entity's columns: the run file, the spatial order, the finite watchdog, the digest.
#include <type_traits>
#include <vector>

namespace cohdem {

// What sets a field apart from the others of its entity. The rest holds for every column alike,
// so it is no flag: each column is saved in the run file and read back by a restart, each
// per-disk column is permuted by the spatial order, each floating-point column is held finite
// by the watchdog (a column left out of any of these would be a bug, not a choice).
enum FieldFlag : unsigned {
  // Disks: changed by the dynamics (the others are set by the preparation and never change).
  // The determinism digest covers these, and the watchdog names them first.
  kEvolving = 1u << 0,
  // Pairs: the two disks of the pair, its sort key, written by whoever builds a pair list (so
  // allocated without zero fill).
  kKey = 1u << 1,
  // Pairs: carried across neighbor-list rebuilds, matched by (i, j).
  kHistory = 1u << 2,
};

// One std::vector member of a snapshot, named like its HDF5 dataset.
template <class Snapshot, class T>
struct Column {
  using value_type = T;
  // The member pointer through an alias: nvcc rewrites a declarator `T C::*x` as `T (C::*x)`,
  // which the host compiler then warns about (-Wparentheses).
  using Member = std::vector<T> Snapshot::*;
  const char* name;
  Member values;
  const char* unit;
  unsigned flags;

  constexpr bool has(FieldFlag flag) const { return (flags & flag) != 0; }
  static constexpr bool is_floating = std::is_floating_point_v<T>;
};

}  // namespace cohdem
