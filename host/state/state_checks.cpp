#include "host/state/state_checks.hpp"

#include <fmt/core.h>

#include <cstddef>

#include "host/state/finite_watchdog.hpp"
#include "kernels/contact_params.hpp"

namespace cohdem {
namespace {

// "" when every column of the snapshot has the length of the first.
template <class Snapshot>
std::string unequal_columns(const Snapshot& s, const char* group) {
  std::string found;
  const char* first_name = nullptr;
  std::size_t first = 0;
  Snapshot::for_each_column([&](const auto& column) {
    const std::size_t n = (s.*column.values).size();
    if (!first_name) {
      first_name = column.name;
      first = n;
    } else if (found.empty() && n != first) {
      found = fmt::format("{}.{} holds {} values and {}.{} {}", group, column.name, n, group, first_name, first);
    }
  });
  return found;
}

// A pair's state is "distant" alone, or "contact" with the sliding and rolling-limit flags.
bool valid_pair_state(unsigned char bits) {
  if (bits == kDistant) return true;
  return (bits & kContact) && (bits & ~(kContact | kSliding | kRollingLimit)) == 0;
}

std::string particle_problem(const ParticleSnapshot& p) {
  const std::pair<const char*, const std::vector<double>*> positive[] = {
      {"diameter", &p.diameter}, {"mass", &p.mass}, {"inertia", &p.inertia}};
  for (const auto& [name, values] : positive)
    for (std::size_t k = 0; k < values->size(); ++k)
      if (!((*values)[k] > 0.0)) return fmt::format("particles.{}[{}] = {} is not positive", name, k, (*values)[k]);
  const std::pair<const char*, const std::vector<double>*> reduced[] = {{"sx", &p.sx}, {"sy", &p.sy}};
  for (const auto& [name, values] : reduced)
    for (std::size_t k = 0; k < values->size(); ++k)
      if (!((*values)[k] >= 0.0 && (*values)[k] < 1.0))
        return fmt::format("particles.{}[{}] = {} is outside [0, 1)", name, k, (*values)[k]);
  return {};
}

std::string contact_problem(const ContactSnapshot& c, int n) {
  for (int k = 0; k < c.size(); ++k) {
    const int i = c.i[k], j = c.j[k];
    if (i < 0 || i >= n) return fmt::format("contacts.i[{}] = {} is outside [0, {})", k, i, n);
    if (j < 0 || j >= n) return fmt::format("contacts.j[{}] = {} is outside [0, {})", k, j, n);
    if (i >= j) return fmt::format("contacts[{}] = ({}, {}) has i >= j", k, i, j);
    if (k > 0 && (c.i[k - 1] > i || (c.i[k - 1] == i && c.j[k - 1] >= j)))
      return fmt::format(
          "contacts[{}] = ({}, {}) is not after contacts[{}] = ({}, {}) (pairs sorted by (i, j), once each)", k, i, j,
          k - 1, c.i[k - 1], c.j[k - 1]);
    if (!valid_pair_state(c.state[k]))
      return fmt::format("contacts.state[{}] = {} is not a pair state (1, or 2 with the flags 4 and 8)", k,
                         int(c.state[k]));
  }
  return {};
}

}  // namespace

std::string state_problem(const SystemState& s) {
  for (std::string found : {unequal_columns(s.particles, "particles"), unequal_columns(s.contacts, "contacts")})
    if (!found.empty()) return found;
  if (s.particles.size() == 0) return "the state holds no disk";
  if (std::string found = first_non_finite(s); !found.empty()) return found + " is not finite";
  for (int a = 0; a < 2; ++a)
    if (!(s.cell.length[a] > 0.0)) return fmt::format("cell_length[{}] = {} is not positive", a, s.cell.length[a]);
  if (s.step < 0) return fmt::format("step = {} is negative", s.step);
  if (std::string found = particle_problem(s.particles); !found.empty()) return found;
  return contact_problem(s.contacts, s.particles.size());
}

}  // namespace cohdem
