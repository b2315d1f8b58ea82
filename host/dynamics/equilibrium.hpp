#pragma once
// The equilibrium criterion of MODEL.md section 5 as one object with explicit tolerances.
#include <string>

#include "host/dynamics/cell_control.hpp"
#include "host/scene/scene.hpp"
#include "kernels/dem_core.hpp"

namespace cohdem {

// Criteria 1-3 are taken on the static forces (kernels/static_balance.hpp); the dashpot share
// of the net forces is measured beside them, for the record.
struct EquilibriumCheck {
  bool force = false, moment = false, stress = false, kinetic = false;
  double max_force = 0, max_moment = 0, stress_error = 0, kinetic_per_grain = 0;  // measured
  double max_dashpot_force = 0, max_dashpot_moment = 0;
  bool converged() const { return force && moment && stress && kinetic; }
  std::string failed() const;  // names of the criteria that do not hold, "" if none
};

class EquilibriumCriterion {
 public:
  // Tolerances in units of the force scale F1 (Scene::force_scale) and the diameter a. Without
  // stress control (fixed cell) the stress criterion is not applied.
  EquilibriumCriterion(const EquilibriumSpec& tolerances, double f1, double pressure, double a, bool stress_controlled);
  // A general stress path: the stress criterion over the components the cell control imposes
  // (sigma_11, sigma_22, the symmetric sigma_12), each against its imposed value.
  EquilibriumCriterion(const EquilibriumSpec& tolerances, double f1, const CellControlSettings& control, double a);

  // `totals` of the last step (kinetic energies), `balance` at the same configuration, `area` of
  // the cell (the stress of the static forces is balance.virial / area).
  EquilibriumCheck check(const StepTotals& totals, const StaticBalance& balance, double area, int n_particles) const;

  double force_tolerance() const { return force_tol_; }
  double moment_tolerance() const { return moment_tol_; }
  double stress_tolerance() const { return stress_tol_; }
  double kinetic_tolerance() const { return kinetic_tol_; }

 private:
  // The components whose error is measured, their targets, and whether the stress criterion
  // applies: a fixed cell's error against P is measured for the record, not required.
  bool measured_[kCellComponents] = {false, false, false};
  double target_[kCellComponents] = {0, 0, 0};
  bool stress_applies_ = false;
  double force_tol_, moment_tol_, stress_tol_, kinetic_tol_;
};

}  // namespace cohdem
