#include "host/state/finite_watchdog.hpp"

#include <fmt/format.h>

#include <cmath>
#include <type_traits>
#include <utility>

#include "kernels/snapshot.hpp"

namespace cohdem {
namespace {

// Calls f(column) for each floating-point column of the snapshot (disk_fields.hpp,
// pair_fields.hpp) whose kEvolving flag is `evolving`. The watchdog looks first at what the
// dynamics writes; the diameter, mass and inertia never change, and no pair field evolves.
template <class Snapshot, class F>
void for_each_real_column(bool evolving, F&& f) {
  Snapshot::for_each_column([&](const auto& column) {
    if constexpr (std::decay_t<decltype(column)>::is_floating)
      if (column.has(kEvolving) == evolving) f(column);
  });
}

// The first non-finite value of those columns, e.g. "particles.vx[12] = nan", or "" when all are finite.
template <class Snapshot>
std::string first_non_finite_in(const Snapshot& snapshot, const char* group, bool evolving) {
  std::string found;
  for_each_real_column<Snapshot>(evolving, [&](const auto& column) {
    const auto& values = snapshot.*column.values;
    for (std::size_t k = 0; k < values.size() && found.empty(); ++k)
      if (!std::isfinite(values[k])) found = fmt::format("{}.{}[{}] = {}", group, column.name, k, values[k]);
  });
  return found;
}

// "disk 17 is the first of 3 disks with a non-finite value (vx = nan, fx = inf)": within one step
// a NaN spreads from its disk to those it interacts with, so the count tells one from many.
std::string first_bad_disk(const Particles& particles) {
  const ParticleSnapshot p = copy_to_host(particles);
  int first = -1, count = 0;
  std::string values;
  for (int k = 0; k < p.size(); ++k) {
    bool bad = false;
    for_each_real_column<ParticleSnapshot>(true, [&](const auto& column) {
      const double v = (p.*column.values)[k];
      if (std::isfinite(v)) return;
      bad = true;
      if (first < 0 || first == k) values += fmt::format("{}{} = {}", values.empty() ? "" : ", ", column.name, v);
    });
    if (!bad) continue;
    if (first < 0) first = k;
    ++count;
  }
  if (first < 0) return "no disk holds a non-finite position, velocity or force";
  return fmt::format("disk {} is the first of {} disk(s) with a non-finite value ({})", first, count, values);
}

}  // namespace

void check_finite_step(long long step, const StepTotals& t, const CellState& cell, const double (&stress)[2][2],
                       const Particles& particles) {
  const std::pair<const char*, double> read[] = {{"kinetic energy (translation)", t.kinetic_translation},
                                                 {"kinetic energy (rotation)", t.kinetic_rotation},
                                                 {"largest force", t.max_force},
                                                 {"largest torque", t.max_torque},
                                                 {"virial xx", t.virial[0][0]},
                                                 {"virial xy", t.virial[0][1]},
                                                 {"virial yx", t.virial[1][0]},
                                                 {"virial yy", t.virial[1][1]},
                                                 {"momentum x", t.momentum[0]},
                                                 {"momentum y", t.momentum[1]},
                                                 {"cell length L1", cell.length[0]},
                                                 {"cell length L2", cell.length[1]},
                                                 {"cell rate dL1/dt", cell.rate[0]},
                                                 {"cell rate dL2/dt", cell.rate[1]},
                                                 {"cell tilt", cell.tilt},
                                                 {"cell shear rate", cell.shear_rate},
                                                 {"stress sigma_11", stress[0][0]},
                                                 {"stress sigma_22", stress[1][1]}};
  for (const auto& [name, value] : read) {
    if (std::isfinite(value)) continue;
    throw NumericalFailure(fmt::format("numerical failure at step {}: {} = {} is not finite; {}", step, name, value,
                                       first_bad_disk(particles)));
  }
}

void check_finite_start(const SystemState& state) {
  const std::string bad = first_non_finite(state);
  if (!bad.empty())
    throw NumericalFailure(
        fmt::format("numerical failure at step {}: the state to start from holds {}, which is "
                    "not finite",
                    state.step, bad));
}

std::string first_non_finite(const SystemState& s) {
  for (const std::string& found :
       {first_non_finite_in(s.particles, "particles", true), first_non_finite_in(s.particles, "particles", false),
        first_non_finite_in(s.contacts, "contacts", false)})
    if (!found.empty()) return found;
  const std::pair<const char*, double> scalars[] = {{"cell_length[0]", s.cell.length[0]},
                                                    {"cell_length[1]", s.cell.length[1]},
                                                    {"cell_rate[0]", s.cell.rate[0]},
                                                    {"cell_rate[1]", s.cell.rate[1]},
                                                    {"cell_shear[0] (tilt)", s.cell.tilt},
                                                    {"cell_shear[1] (shear rate)", s.cell.shear_rate},
                                                    {"stress[0][0]", s.stress[0][0]},
                                                    {"stress[0][1]", s.stress[0][1]},
                                                    {"stress[1][0]", s.stress[1][0]},
                                                    {"stress[1][1]", s.stress[1][1]},
                                                    {"time", s.time},
                                                    {"pressure", s.pressure}};
  for (const auto& [name, value] : scalars)
    if (!std::isfinite(value)) return fmt::format("{} = {}", name, value);
  return "";
}

}  // namespace cohdem
