#pragma once
// One sample in time: the kernels' particle system plus the cell and its control, advanced step
// by step; "run until equilibrium or the time budget is spent".
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "host/dynamics/cell_control.hpp"
#include "host/dynamics/damping_gate.hpp"
#include "host/dynamics/equilibrium.hpp"
#include "host/scene/scene.hpp"
#include "host/state/state_record.hpp"
#include "host/state/system_state.hpp"
#include "kernels/dem_core.hpp"
#include "kernels/team_steps.hpp"

namespace cohdem {

struct RelaxResult {
  bool equilibrated = false;
  // Stopped because the cell's strain since the start passed the limit (a stress the sample
  // cannot hold: Simulation::relax's max_strain); `strain` is that strain at the last check.
  bool strain_exceeded = false;
  double strain = 0.0;
  EquilibriumCheck last_check;
  double simulated_time = 0.0;  // spent in this call
  double wall_seconds = 0.0;
};

// Called every `progress_seconds` of wall time during a relaxation.
struct Progress {
  double time, pressure, phi, kinetic_per_grain, max_force, elapsed_wall,
      budget_wall;  // budget_wall: seconds to the end of the budget at this pace
};

// Which kernels step a sample (kernels/team_steps.hpp): the team path, many steps per launch,
// or the device-wide kernels, a launch per phase of each step. Both give the same states bit for
// bit on CPU backends; kAuto takes the team path up to team_path_max_disks() disks.
enum class SteppingPath { kAuto, kDeviceWide, kTeam };

class Lockstep;
class Relaxation;
class SteppingTask;

class Simulation {
 public:
  // `state` holds particles (and, on restart, forces, contacts and stress). With
  // `has_forces` false the forces at the initial configuration are computed first.
  Simulation(const Scene& scene, const SystemState& state, bool has_forces);

  void set_cell_control(const CellControlSettings& settings);
  // Local damping of the grains' motion (kernels/integrator.hpp), for relaxations only. With
  // `settle_time` > 0 it acts only once the contact counts have held for that long, within a
  // small band (damping_gate.hpp), checked at each equilibrium check of relax().
  void set_local_damping(double lambda, double settle_time = 0.0) {
    gate_ = DampingGate(lambda, settle_time, size());
    core_.set_local_damping(gate_.initial());
  }

  // Advances one time step: begin_step(), the kernels' step (DemCore::step_together), end_step().
  const StepTotals& step();
  // The two halves of step() around the kernels' step, which a Lockstep takes for several
  // samples at once: the cell's prediction, then its correction with the new forces.
  StepRequest begin_step();
  void end_step(const StepTotals& totals);

  void set_stepping_path(SteppingPath path) { path_ = path; }
  // The steps the team path may take next for `task`, in one launch: up to the task's next own
  // work and the next time-series row. 0 where the device-wide path takes the next step (the
  // path asked for, a sample above the team path's size, a list not yet built, a sheared cell,
  // whose re-mappings are the host's).
  long long team_steps_for(const SteppingTask& task) const;
  // The two halves of a team launch of `steps` steps (DemCore::step_in_teams): the request from
  // this sample's state, then the state taken back. A step the team handed back (a rebuild) is
  // finished here; a non-finite step throws NumericalFailure. Returns the steps taken.
  TeamRequest begin_team_steps(long long steps) const;
  long long end_team_steps(const TeamRequest& request);
  // Steps taken so far on the team path, the neighbor builds it did in the team, and the steps
  // it handed back for a rebuild.
  long long team_steps() const { return team_steps_; }
  long long team_builds() const { return team_builds_; }
  long long team_rebuilds() const { return team_rebuilds_; }
  // Whether the team path builds neighbor lists in the team, and the room it keeps for pairs
  // (DemCore::set_team_builds, set_team_list_headroom): neither changes a result.
  void set_team_builds(bool on, double headroom = kTeamListHeadroom) {
    core_.set_team_builds(on);
    core_.set_team_list_headroom(headroom);
  }

  // Steps taken with the other samples of `lockstep` (lockstep.hpp) from now on; nullptr: alone.
  void set_lockstep(Lockstep* lockstep) { lockstep_ = lockstep; }

  // Runs until the equilibrium criterion holds (checked every `check_every` steps of the global
  // step count) or `max_time` of simulated time is spent, or, at a check, the cell's strain since
  // the start (strain_since) exceeds `max_strain`.
  RelaxResult relax(const EquilibriumCriterion& criterion, double max_time, int check_every,
                    const std::function<void(const Progress&)>& on_progress = nullptr, double progress_seconds = 5.0,
                    double max_strain = HUGE_VAL);
  // Advances `steps` time steps.
  void advance(long long steps);

  // The criterion at the current configuration (static forces, kinetic energy of the last step).
  EquilibriumCheck check(const EquilibriumCriterion& criterion) const;

  SystemState snapshot() const;  // copies particles and contacts to the host
  const StepTotals& totals() const { return totals_; }
  const double (&stress() const)[2][2] { return stress_; }
  double time() const { return time_; }
  long long step_count() const { return step_; }
  double dt() const { return dt_; }
  double solid_fraction() const;
  double coordination() const;  // z = 2 N_c / N over interacting pairs
  int size() const { return core_.particles().size(); }
  const CellState& cell() const { return cell_; }
  int remaps() const { return remaps_; }  // tilt re-mappings so far (remap_if_tilted)
  // The tilt as if never re-mapped: the shear the cell has taken since it was created.
  double unwrapped_tilt() const { return cell_.tilt + remapped_tilt_; }
  // The tilt, as a fraction of L1, past which the cell is re-mapped (0.5, the least skewed
  // cell). Larger values keep a more skewed cell, valid while its widths exceed twice the
  // neighbor cutoff: the tests compare both.
  void set_remap_tilt(double fraction) { remap_fraction_ = fraction; }

  // Time-series rows recorded every `timeseries_every` steps since the last take.
  std::vector<TimeSeriesRow> take_timeseries();

 private:
  friend class Relaxation;
  void run(SteppingTask& task);  // alone, or with the lockstep's other samples
  void update_stress();
  void set_response(const PeriodicCell& evaluated);  // after a force evaluation at these strain rates
  void record_row();
  void remap_if_tilted();

  DemCore core_;
  Lockstep* lockstep_ = nullptr;
  SteppingPath path_ = SteppingPath::kAuto;
  long long team_steps_ = 0, team_builds_ = 0, team_rebuilds_ = 0;
  DampingGate gate_;
  CellControl control_;
  CellState cell_;
  StepTotals totals_;
  double stress_[2][2] = {{0, 0}, {0, 0}};
  // How stress_ answers the strain rates (cell_control.hpp); none known at a restart, before the
  // first step: a saved state carries no dashpot response, and a resumed run must step as the
  // uninterrupted one does.
  StressResponse response_;
  PeriodicCell last_mid_;  // the cell of the step under way, at mid-step
  double pressure_ = 0.0;
  double time_ = 0.0, dt_ = 0.0, grain_area_ = 0.0;
  long long step_ = 0;
  int timeseries_every_ = 1000;
  int remaps_ = 0;
  double remapped_tilt_ = 0.0;  // the whole lengths taken off the tilt by the re-mappings
  double remap_fraction_ = 0.5;
  std::vector<TimeSeriesRow> rows_;
};

// The largest strain of the cell from lengths (l1, l2) and unwrapped tilt `tilt` to those of
// `now`: max(|ln(L1 / l1)|, |ln(L2 / l2)|, |tilt change| / L2).
double strain_since(double l1, double l2, double tilt, const Simulation& now);

// The equilibrium criterion of a scene at pressure P.
EquilibriumCriterion criterion_for(const Scene& scene, double pressure, bool stress_controlled);
// Stress control of a scene at pressure P (cap from I_a, mass from cell_mass).
CellControlSettings stress_control_for(const Scene& scene, double pressure, const ParticleSnapshot& grains);

}  // namespace cohdem
