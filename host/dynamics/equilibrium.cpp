#include "host/dynamics/equilibrium.hpp"

#include <algorithm>
#include <cmath>

namespace cohdem {

std::string EquilibriumCheck::failed() const {
  std::string out;
  auto add = [&](bool ok, const char* name) {
    if (!ok) out += (out.empty() ? "" : ", ") + std::string(name);
  };
  add(force, "force");
  add(moment, "moment");
  add(stress, "stress");
  add(kinetic, "kinetic");
  return out;
}

EquilibriumCriterion::EquilibriumCriterion(const EquilibriumSpec& tol, double f1, double pressure, double a,
                                           bool stress_controlled)
    : EquilibriumCriterion(tol, f1, CellControlSettings::isotropic(pressure), a) {
  stress_applies_ = stress_controlled;
}

EquilibriumCriterion::EquilibriumCriterion(const EquilibriumSpec& tol, double f1, const CellControlSettings& control,
                                           double a) {
  for (int c = 0; c < kCellComponents; ++c) {
    measured_[c] = control.stress_controlled(c);
    target_[c] = control.stress[c];
    stress_applies_ = stress_applies_ || measured_[c];
  }
  force_tol_ = tol.force * f1;
  moment_tol_ = tol.moment * f1 * a;
  stress_tol_ = tol.stress * f1 / a;
  kinetic_tol_ = tol.kinetic * f1 * a;
}

EquilibriumCheck EquilibriumCriterion::check(const StepTotals& totals, const StaticBalance& balance, double area,
                                             int n_particles) const {
  EquilibriumCheck c;
  c.max_force = balance.max_force;
  c.max_moment = balance.max_moment;
  c.max_dashpot_force = balance.max_dashpot_force;
  c.max_dashpot_moment = balance.max_dashpot_moment;
  double stress[2][2];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) stress[a][b] = balance.virial[a][b] / area;
  for (int k = 0; k < kCellComponents; ++k)
    if (measured_[k]) c.stress_error = std::max(c.stress_error, std::abs(stress_component(stress, k) - target_[k]));
  // A disk with no interacting pair spins freely forever (nothing can brake it) and carries no
  // force: its spin does not count against equilibrium (docs/NUMERICS.md).
  c.kinetic_per_grain = (totals.kinetic_translation + totals.kinetic_rotation - totals.free_rotation) / n_particles;
  c.force = c.max_force < force_tol_;
  c.moment = c.max_moment < moment_tol_;
  c.stress = !stress_applies_ || c.stress_error < stress_tol_;
  c.kinetic = c.kinetic_per_grain < kinetic_tol_;
  return c;
}

}  // namespace cohdem
