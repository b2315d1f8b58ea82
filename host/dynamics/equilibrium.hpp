#pragma once
// The equilibrium criterion of MODEL.md section 5 as one object with explicit tolerances.
#include <string>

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

  // `totals` of the last step (kinetic energies), `balance` at the same configuration, `area` of
  // the cell (the stress of the static forces is balance.virial / area).
  EquilibriumCheck check(const StepTotals& totals, const StaticBalance& balance, double area, int n_particles) const;

  double force_tolerance() const { return force_tol_; }
  double moment_tolerance() const { return moment_tol_; }
  double stress_tolerance() const { return stress_tol_; }
  double kinetic_tolerance() const { return kinetic_tol_; }

 private:
  double pressure_;
  bool stress_controlled_;
  double force_tol_, moment_tol_, stress_tol_, kinetic_tol_;
};

}  // namespace cohdem
