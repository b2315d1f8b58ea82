#include "host/state/finite_watchdog.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>
#include <vector>

#include "kernels/snapshot.hpp"

namespace cohdem {
namespace {

using ParticleArray = std::vector<double> ParticleSnapshot::*;
// What the dynamics writes, in the order a disk's values are named; the diameter, mass and
// inertia never change.
constexpr std::pair<const char*, ParticleArray> kMoving[] = {
    {"sx", &ParticleSnapshot::sx},       {"sy", &ParticleSnapshot::sy},
    {"vx", &ParticleSnapshot::vx},       {"vy", &ParticleSnapshot::vy},
    {"theta", &ParticleSnapshot::theta}, {"omega", &ParticleSnapshot::omega},
    {"fx", &ParticleSnapshot::fx},       {"fy", &ParticleSnapshot::fy},
    {"torque", &ParticleSnapshot::torque}};
constexpr std::pair<const char*, ParticleArray> kFixed[] = {
    {"diameter", &ParticleSnapshot::diameter}, {"mass", &ParticleSnapshot::mass},
    {"inertia", &ParticleSnapshot::inertia}};

using ContactArray = std::vector<double> ContactSnapshot::*;
constexpr std::pair<const char*, ContactArray> kContactArrays[] = {
    {"normal_force", &ContactSnapshot::normal_force},
    {"tangential_force", &ContactSnapshot::tangential_force},
    {"rolling_moment", &ContactSnapshot::rolling_moment}};

// "disk 17 is the first of 3 disks with a non-finite value (vx = nan, fx = inf)": within one step
// a NaN spreads from its disk to those it interacts with, so the count tells one from many.
std::string first_bad_disk(const Particles& particles) {
  const ParticleSnapshot p = copy_to_host(particles);
  int first = -1, count = 0;
  std::string values;
  for (int k = 0; k < p.size(); ++k) {
    bool bad = false;
    for (const auto& [name, array] : kMoving) {
      const double v = (p.*array)[k];
      if (std::isfinite(v)) continue;
      bad = true;
      if (first < 0 || first == k) values += fmt::format("{}{} = {}", values.empty() ? "" : ", ", name, v);
    }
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
  const std::pair<const char*, double> read[] = {
      {"kinetic energy (translation)", t.kinetic_translation},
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
      {"stress sigma_11", stress[0][0]},
      {"stress sigma_22", stress[1][1]}};
  for (const auto& [name, value] : read) {
    if (std::isfinite(value)) continue;
    throw NumericalFailure(fmt::format("numerical failure at step {}: {} = {} is not finite; {}", step, name,
                                       value, first_bad_disk(particles)));
  }
}

void check_finite_start(const SystemState& state) {
  const std::string bad = first_non_finite(state);
  if (!bad.empty())
    throw NumericalFailure(fmt::format("numerical failure at step {}: the state to start from holds {}, which is "
                                       "not finite", state.step, bad));
}

std::string first_non_finite(const SystemState& s) {
  auto in_particles = [&](const auto& arrays) -> std::string {
    for (const auto& [name, array] : arrays)
      for (std::size_t k = 0; k < (s.particles.*array).size(); ++k)
        if (!std::isfinite((s.particles.*array)[k]))
          return fmt::format("particles.{}[{}] = {}", name, k, (s.particles.*array)[k]);
    return "";
  };
  for (const std::string& found : {in_particles(kMoving), in_particles(kFixed)})
    if (!found.empty()) return found;
  for (const auto& [name, array] : kContactArrays)
    for (std::size_t k = 0; k < (s.contacts.*array).size(); ++k)
      if (!std::isfinite((s.contacts.*array)[k]))
        return fmt::format("contacts.{}[{}] = {}", name, k, (s.contacts.*array)[k]);
  const std::pair<const char*, double> scalars[] = {
      {"cell_length[0]", s.cell.length[0]}, {"cell_length[1]", s.cell.length[1]},
      {"cell_rate[0]", s.cell.rate[0]},     {"cell_rate[1]", s.cell.rate[1]},
      {"stress[0][0]", s.stress[0][0]},     {"stress[0][1]", s.stress[0][1]},
      {"stress[1][0]", s.stress[1][0]},     {"stress[1][1]", s.stress[1][1]},
      {"time", s.time},                     {"pressure", s.pressure}};
  for (const auto& [name, value] : scalars)
    if (!std::isfinite(value)) return fmt::format("{} = {}", name, value);
  return "";
}

}  // namespace cohdem
