#include "host/dynamics/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "host/dynamics/interruption.hpp"
#include "host/dynamics/lockstep.hpp"
#include "host/dynamics/relaxation.hpp"
#include "host/state/finite_watchdog.hpp"

namespace cohdem {
namespace {

NeighborSettings neighbor_settings(const Scene& scene) {
  NeighborSettings n;
  n.range = scene.material.f0 > 0.0 ? scene.material.d0 : 0.0;
  n.skin = scene.numerics.skin * scene.grains.d_max;
  n.d_max = scene.grains.d_max;
  return n;
}

}  // namespace

EquilibriumCriterion criterion_for(const Scene& scene, double pressure, bool stress_controlled) {
  return EquilibriumCriterion(scene.equilibrium, scene.force_scale(pressure), pressure, scene.grains.d_max,
                              stress_controlled);
}

double strain_since(double l1, double l2, double tilt, const Simulation& now) {
  const CellState& c = now.cell();
  return std::max({std::abs(std::log(c.length[0] / l1)), std::abs(std::log(c.length[1] / l2)),
                   std::abs(now.unwrapped_tilt() - tilt) / c.length[1]});
}

CellControlSettings stress_control_for(const Scene& scene, double pressure, const ParticleSnapshot& grains) {
  CellControlSettings s = CellControlSettings::isotropic(pressure);
  Scene at_p = scene;
  at_p.program.pressure = pressure;
  const double t0 = at_p.inertial_time();
  // Mass unit of the cell: (F1 / a) T0^2, so that a stress error of order F1 / a changes the
  // strain rate by order 1 / T0 in a time T0, whatever P and N; or the grains' total mass
  // (docs/NUMERICS.md, "Stress control").
  double sample_mass = 0.0;
  for (double m : grains.mass) sample_mass += m;
  const double unit =
      scene.numerics.cell_mass_per_sample ? sample_mass : scene.force_scale(pressure) / scene.grains.d_max * t0 * t0;
  s.mass = scene.numerics.cell_mass * unit;
  s.max_strain_rate = scene.numerics.inertia_number / t0;
  s.damping = scene.numerics.cell_damping / t0;
  return s;
}

Simulation::Simulation(const Scene& scene, const SystemState& state, bool has_forces)
    : core_(scene.contact_params(), neighbor_settings(scene)),
      control_(CellControlSettings{}),
      cell_(state.cell),
      pressure_(state.pressure),
      time_(state.time),
      dt_(scene.time_step()),
      step_(state.step),
      timeseries_every_(scene.output.timeseries_every) {
  check_finite_start(state);  // finite_watchdog.hpp: nothing non-finite reaches the kernels
  copy_to_device(state.particles, core_.particles());
  for (double d : state.particles.diameter) grain_area_ += M_PI * d * d / 4.0;
  if (has_forces) {
    core_.set_contacts(state.contacts);
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) stress_[a][b] = state.stress[a][b];
  } else {
    const PeriodicCell now = periodic_cell_of(cell_);
    totals_ = core_.evaluate(now);
    update_stress();
    set_response(now);
    check_finite_step(step_, totals_, cell_, stress_, core_.particles());  // finite_watchdog.hpp
  }
}

void Simulation::set_cell_control(const CellControlSettings& settings) {
  control_ = CellControl(settings);
  double p = 0.0;
  if (settings.isotropic_pressure(p)) pressure_ = p;
}

void Simulation::set_response(const PeriodicCell& evaluated) { response_ = response_at(totals_.viscous, evaluated); }

void Simulation::update_stress() { stress_of_virial(totals_.virial, cell_, stress_); }

const StepTotals& Simulation::step() {
  std::vector<StepRequest> one{begin_step()};
  DemCore::step_together(one);
  if (one[0].error) std::rethrow_exception(one[0].error);
  end_step(one[0].totals);
  return totals_;
}

StepRequest Simulation::begin_step() {
  StepRequest r;
  r.core = &core_;
  r.dt = dt_;
  control_.begin_step(cell_, stress_, response_, dt_, r.mid, r.after);
  last_mid_ = r.mid;
  return r;
}

void Simulation::end_step(const StepTotals& totals) {
  totals_ = totals;
  update_stress();
  set_response(last_mid_);  // the pair forces took the mid-step strain rates
  control_.end_step(cell_, stress_, response_, dt_);
  remap_if_tilted();
  ++step_;
  time_ += dt_;
  check_finite_step(step_, totals_, cell_, stress_, core_.particles());  // before anything is recorded
  if (step_ % timeseries_every_ == 0) record_row();
}

// A tilt past half a length re-maps the cell to the equivalent one of tilt - k L1 (LAMMPS's
// triclinic flip): the same lattice of images, so every disk keeps its place and every pair its
// nearest image, contact and history (DemCore::shift_images); only the reduced coordinates and
// the neighbor grid change. The width across the slanted faces then stays above
// L1 / sqrt(1 + (L1 / 2 L2)^2), 0.89 L1 in a square cell.
void Simulation::remap_if_tilted() {
  const double l1 = cell_.length[0];
  if (!(std::abs(cell_.tilt) > remap_fraction_ * l1)) return;
  const int k = int(std::lround(cell_.tilt / l1));
  cell_.tilt -= k * l1;
  remapped_tilt_ += k * l1;
  core_.shift_images(k);
  ++remaps_;
}

void Simulation::record_row() {
  rows_.push_back({time_, cell_.length[0], cell_.length[1], stress_[0][0], stress_[1][1],
                   totals_.kinetic_translation + totals_.kinetic_rotation, totals_.max_force, totals_.max_torque,
                   coordination()});
}

std::vector<TimeSeriesRow> Simulation::take_timeseries() {
  std::vector<TimeSeriesRow> out;
  out.swap(rows_);
  return out;
}

double Simulation::solid_fraction() const { return grain_area_ / (cell_.length[0] * cell_.length[1]); }

double Simulation::coordination() const { return 2.0 * totals_.interacting / std::max(1, size()); }

RelaxResult Simulation::relax(const EquilibriumCriterion& criterion, double max_time, int check_every,
                              const std::function<void(const Progress&)>& on_progress, double progress_seconds,
                              double max_strain) {
  Relaxation task(*this, criterion, max_time, check_every, on_progress, progress_seconds, max_strain);
  run(task);
  return task.result();
}

void Simulation::advance(long long steps) {
  StepCount task(*this, steps);
  run(task);
}

void Simulation::run(SteppingTask& task) {
  if (lockstep_) return lockstep_->step_until_finished(task);
  while (!task.finished()) {
    stop_if_requested();
    if (const long long steps = team_steps_for(task); steps > 0) {
      std::vector<TeamRequest> one{begin_team_steps(steps)};
      DemCore::step_in_teams(one);
      task.after_steps(end_team_steps(one[0]));
    } else {
      step();
      task.after_steps(1);
    }
  }
}

long long Simulation::team_steps_for(const SteppingTask& task) const {
  if (path_ == SteppingPath::kDeviceWide || (path_ == SteppingPath::kAuto && size() > team_path_max_disks())) return 0;
  if (!core_.list_valid() || is_sheared(cell_) || !control_.settings().keeps_rectangle()) return 0;
  // At most a thousand: an interruption is seen between launches.
  return std::min({task.steps_ahead(), timeseries_every_ - step_ % timeseries_every_, 1000LL});
}

TeamRequest Simulation::begin_team_steps(long long steps) const {
  TeamRequest q;
  q.core = const_cast<DemCore*>(&core_);
  q.dt = dt_;
  q.max_steps = int(steps);
  q.control = control_.settings();
  q.cell = cell_;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) q.stress[a][b] = stress_[a][b];
  q.response = response_;
  q.time = time_;
  q.step = step_;
  return q;
}

long long Simulation::end_team_steps(const TeamRequest& q) {
  cell_ = q.cell;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) stress_[a][b] = q.stress[a][b];
  response_ = q.response;
  time_ = q.time;
  step_ = q.step;
  long long taken = q.steps_done;
  team_builds_ += q.list_builds;
  if (taken > 0) totals_ = q.totals;
  if (q.stop == TeamStop::kNonFinite) check_finite_step(step_, totals_, cell_, stress_, core_.particles());
  // Only the last step of a launch can fall on a row (team_steps_for).
  if (taken > 0 && step_ % timeseries_every_ == 0) record_row();
  if (q.stop == TeamStop::kRebuild) {  // the step under way, drifted: rebuilt and finished here
    std::vector<StepRequest> one{finishing_step(q)};
    last_mid_ = q.mid;
    DemCore::step_together(one);
    if (one[0].error) std::rethrow_exception(one[0].error);
    end_step(one[0].totals);
    ++taken;
    ++team_rebuilds_;
  }
  team_steps_ += taken;
  return taken;
}

EquilibriumCheck Simulation::check(const EquilibriumCriterion& criterion) const {
  return criterion.check(totals_, core_.static_balance(), cell_.length[0] * cell_.length[1], size());
}

SystemState Simulation::snapshot() const {
  SystemState s;
  s.particles = copy_to_host(core_.particles());
  s.contacts = copy_to_host(core_.contacts());
  s.cell = cell_;
  s.time = time_;
  s.step = step_;
  s.pressure = pressure_;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) s.stress[a][b] = stress_[a][b];
  return s;
}

}  // namespace cohdem
