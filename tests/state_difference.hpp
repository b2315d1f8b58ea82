#pragma once
// Bitwise comparison of two states, for the tests of paths that must give the same bits
// (batched samples, the team path).
#include <cstring>
#include <string>

#include "host/state/system_state.hpp"

namespace cohdem::test {

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

template <class Snapshot>
std::string first_difference(const Snapshot& a, const Snapshot& b, const char* what) {
  std::string out;
  Snapshot::for_each_column([&](const auto& column) {
    const auto& x = a.*column.values;
    const auto& y = b.*column.values;
    if (!out.empty()) return;
    if (x.size() != y.size()) out = std::string(what) + "." + column.name + ": lengths differ";
    for (size_t k = 0; out.empty() && k < x.size(); ++k)
      if (!same_bits(x[k], y[k])) out = std::string(what) + "." + column.name + "[" + std::to_string(k) + "] differs";
  });
  return out;
}

// "" when the two states are the same bits.
std::string difference(const SystemState& a, const SystemState& b) {
  std::string d = first_difference(a.particles, b.particles, "disks");
  if (d.empty()) d = first_difference(a.contacts, b.contacts, "contacts");
  if (d.empty() && !same_bits(a.cell.length, b.cell.length)) d = "cell lengths differ";
  if (d.empty() && !same_bits(a.cell.rate, b.cell.rate)) d = "cell rates differ";
  if (d.empty() && !same_bits(a.stress, b.stress)) d = "stresses differ";
  if (d.empty() && (a.step != b.step || !same_bits(a.time, b.time))) d = "times differ";
  return d;
}

}  // namespace cohdem::test
