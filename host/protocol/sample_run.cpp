#include "host/protocol/sample_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "host/dynamics/interruption.hpp"
#include "host/dynamics/remaining_time.hpp"
#include "host/dynamics/simulation.hpp"
#include "host/io/run_file.hpp"
#include "host/protocol/preparation.hpp"
#include "host/protocol/sample_file.hpp"
#include "host/state/finite_watchdog.hpp"
#include "host/state/state_summary.hpp"
#include "kernels/neighbor_list.hpp"

namespace cohdem {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

StateRecord make_record(const Scene& scene, const Stage& stage, int index, SystemState state) {
  StateRecord r;
  r.label = stage.label;
  r.branch = stage.branch;
  r.stage = index;
  r.summary = summarize(state, scene.zero_force(state.pressure));
  r.state = std::move(state);
  return r;
}

// Fixed cell, Maxwell velocities, until every disk belongs to one cluster (checked every T0/2).
StateRecord aggregate(const Scene& scene, const Stage& stage, int index, SystemState start, std::uint64_t seed,
                      const std::function<void(StageProgress&)>& report, double progress_seconds, Lockstep* lockstep,
                      std::vector<TimeSeriesRow>& rows) {
  const auto t0 = Clock::now();
  const double v_star = std::sqrt(scene.material.f0 * scene.material.d0 / scene.grains.mass_max);
  maxwell_velocities(start.particles, scene.sample.v0 * v_star, seed, scene.sample.agitate_rotation);
  Simulation sim(scene, start, /*has_forces=*/false);
  sim.set_lockstep(lockstep);
  const double unit = scene.inertial_time();
  const long long chunk = std::max<long long>(1, (long long)std::ceil(0.5 * unit / sim.dt()));
  const double budget = scene.sample.aggregation_time * unit;
  const double t_start = sim.time();
  int clusters = cluster_count(sim.size(), sim.snapshot().contacts);
  auto last = Clock::now();
  while (clusters > 1 && sim.time() - t_start < budget) {
    sim.advance(chunk);
    clusters = cluster_count(sim.size(), sim.snapshot().contacts);
    if (report && seconds_since(last) >= progress_seconds) {
      last = Clock::now();
      StageProgress p;
      p.time = (sim.time() - t_start) / unit;
      p.phi = sim.solid_fraction();
      p.kinetic_per_grain = (sim.totals().kinetic_translation + sim.totals().kinetic_rotation) / sim.size();
      p.max_force = sim.totals().max_force;
      p.clusters = clusters;
      p.elapsed = seconds_since(t0);
      // At most: the budget's simulated time left, at the pace so far.
      p.budget_left = remaining_seconds(p.elapsed, sim.time() - t_start, budget - (sim.time() - t_start));
      report(p);
    }
  }
  StateRecord r = make_record(scene, stage, index, sim.snapshot());
  r.equilibrated = clusters == 1;
  r.stage_time = sim.time() - t_start;
  r.wall_seconds = seconds_since(t0);
  rows = sim.take_timeseries();
  return r;
}

StateRecord relax(const Scene& scene, const Stage& stage, int index, const SystemState& start, bool has_forces,
                  const std::function<void(StageProgress&)>& report, double progress_seconds, Lockstep* lockstep,
                  std::vector<TimeSeriesRow>& rows) {
  SystemState s = start;
  s.pressure = stage.pressure;
  Simulation sim(scene, s, has_forces);
  sim.set_lockstep(lockstep);
  // A path state takes its scales (T0, F1, the cell's inertia and cap) at the path's p0, and
  // imposes its own stresses; the isotropic program's at its pressure.
  const double scale = stage.on_path ? stage.scale_pressure : stage.pressure;
  CellControlSettings control = stress_control_for(scene, scale, s.particles);
  if (stage.on_path) {
    for (int c = 0; c < kCellComponents; ++c) {
      control.control[c] = stage.control.control[c];
      control.stress[c] = stage.control.stress[c];
      control.rate[c] = stage.control.rate[c];
    }
  }
  sim.set_cell_control(control);
  const double unit = scene.inertial_time_at(scale);
  sim.set_local_damping(scene.numerics.local_damping, scene.numerics.local_damping_settle_time * unit);
  const double t_start = sim.time();
  const EquilibriumCriterion criterion =
      stage.on_path ? EquilibriumCriterion(scene.equilibrium, scene.force_scale(scale), control, scene.grains.d_max)
                    : criterion_for(scene, stage.pressure, true);
  const RelaxResult res = sim.relax(
      criterion, scene.program.max_time * unit, scene.numerics.check_every,
      [&](const Progress& pr) {
        if (!report) return;
        StageProgress p;
        p.time = (pr.time - t_start) / unit;
        p.pressure = pr.pressure;
        p.phi = pr.phi;
        p.kinetic_per_grain = pr.kinetic_per_grain;
        p.max_force = pr.max_force;
        p.elapsed = pr.elapsed_wall;
        p.budget_left = pr.budget_wall;
        report(p);
      },
      progress_seconds, stage.on_path ? scene.path.failure_strain : HUGE_VAL);
  StateRecord r = make_record(scene, stage, index, sim.snapshot());
  const EquilibriumCheck& c = res.last_check;
  r.equilibrated = res.equilibrated;
  r.criteria = {c.force, c.moment, c.stress, c.kinetic};
  r.measures = {c.max_force,         c.max_moment,        c.stress_error,
                c.kinetic_per_grain, c.max_dashpot_force, c.max_dashpot_moment};
  r.stage_time = res.simulated_time;
  r.wall_seconds = res.wall_seconds;
  if (stage.on_path) {
    PathPoint& q = r.path;
    q.on_path = true;
    q.x = stage.x;
    q.theta = stage.theta;
    q.p0 = stage.scale_pressure;
    for (int k = 0; k < kCellComponents; ++k) {
      q.stress_controlled[k] = control.stress_controlled(k);
      q.imposed[k] = q.stress_controlled[k] ? control.stress[k] : 0.0;
    }
    q.strain = res.strain;
    q.failed = !res.equilibrated;
  }
  rows = sim.take_timeseries();
  return r;
}

// The stage after state `last`: the next one, or, after a failed path state, the end of its path.
int next_stage(const std::vector<Stage>& plan, const StateRecord& last) {
  return plan[last.stage].on_path && !last.equilibrated ? plan[last.stage].path_end : last.stage + 1;
}

}  // namespace

std::string sample_file(const Scene& scene, const SampleId& id) {
  return (std::filesystem::path(scene.output.directory) / fmt::format("{}_s{}.h5", sample_type_name(id.type), id.seed))
      .string();
}

SampleOutcome run_sample(const Scene& scene, const SampleId& id, const SampleCallbacks& cb) {
  const std::vector<Stage> plan = sample_plan(scene, id.type);
  const std::string path = sample_file(scene, id);
  SampleOutcome out;
  for (const auto& o : cb.observers) out.observer_seconds.emplace_back(o->name(), 0.0);
  // Runs observer q's step f and adds its wall time.
  const auto observe = [&](size_t q, const auto& f) {
    const auto start = Clock::now();
    f(*cb.observers[q]);
    out.observer_seconds[q].second += seconds_since(start);
  };
  SystemState state;
  int next = 0;
  int state_stage = -1;  // the stage the state in memory closed
  bool file_exists = RunFile::present(path);
  if (file_exists) {
    if (RunFile::scene_text(path) != scene.text)
      throw InputFileError(path + " was written by another scene; choose another output.directory");
    // Every state this run goes on from, and what the appends write through, checked before
    // anything is computed or written (a damaged one is named, with the way out).
    RunFile::check_before_append(path);
    out.states = RunFile::state_count(path);
    if (out.states > 0) {
      StateRecord last = RunFile::read_state(path, out.states - 1);
      // State k closes stage k, except past a failed path state, whose path's other stages are
      // never run: there the stages go on at the path's end.
      const bool in_place =
          last.stage == out.states - 1 ||
          (last.stage > out.states - 1 && last.stage < int(plan.size()) && plan[last.stage].on_path);
      if (last.stage < 0 || last.stage >= int(plan.size()) || !in_place)
        throw InputFileError(
            fmt::format("{}: state {} closes stage {}, which this scene's plan of {} stages "
                        "does not have at that place",
                        path, out.states - 1, last.stage, plan.size()));
      if (!last.equilibrated && plan[last.stage].kind != Stage::Kind::fluid && !plan[last.stage].on_path &&
          scene.program.stop_on_failure) {
        out.failed = true;
        out.message = fmt::format(
            "stopped at state {} ({}), which missed its goal; raise the budget in a new "
            "scene or set program.on_failure = \"continue\"",
            last.stage, last.label);
        return out;
      }
      next = next_stage(plan, last);
      state_stage = last.stage;
      state = std::move(last.state);
      if (cb.resumed && next < int(plan.size())) cb.resumed(out.states);
    }
  }
  for (int k = next; k < int(plan.size());) {
    const Stage& stage = plan[k];
    // A probe direction, or the program after a path, starts again from an earlier state, read
    // back from the run file (the same bits as when it was saved).
    if (stage.from >= 0 && stage.from != state_stage) {
      const std::vector<StateRecord> records = RunFile::read_records(path);
      int found = -1;
      for (int j = 0; j < int(records.size()); ++j)
        if (records[j].stage == stage.from) found = j;
      if (found < 0)
        throw InputFileError(fmt::format("{}: no state closes stage {} ({}), which stage {} ({}) starts from",
                                             path, stage.from, plan[stage.from].label, k, stage.label));
      state = RunFile::read_state(path, found).state;
      state_stage = stage.from;
    }
    const auto report = [&](StageProgress& p) {
      p.stage = k;
      p.stages = int(plan.size());
      p.info = &stage;
      if (cb.progress) cb.progress(p);
    };
    // The state after the fluid has no forces yet; every later one carries them.
    const bool has_forces = k >= 2;
    std::vector<TimeSeriesRow> rows;
    StateRecord rec;
    try {
      switch (stage.kind) {
        case Stage::Kind::fluid: {
          const auto t0 = Clock::now();
          rec = make_record(scene, stage, k,
                            scene.sample.from.empty() ? hard_disk_fluid(scene.grains, scene.sample.n, scene.sample.phi,
                                                                        id.seed, scene.sample.mc_sweeps)
                                                      : sample_from_file(scene));
          rec.equilibrated = true;
          rec.wall_seconds = seconds_since(t0);
          break;
        }
        case Stage::Kind::aggregate:
          rec = aggregate(scene, stage, k, state, id.seed, report, cb.progress_seconds, cb.lockstep, rows);
          break;
        case Stage::Kind::relax:
          // A cohesionless gas that moves (sample.gas_V0_over_VP): Maxwell velocities at the
          // velocity scale of its pressure, a sqrt(P / m) = a / T0, as its compression starts.
          if (id.type == SampleType::cohesionless && plan[k - 1].kind == Stage::Kind::fluid && scene.sample.gas_v0 > 0)
            maxwell_velocities(state.particles,
                               scene.sample.gas_v0 * scene.grains.d_max / scene.inertial_time_at(stage.pressure),
                               id.seed);
          rec = relax(scene, stage, k, state, has_forces, report, cb.progress_seconds, cb.lockstep, rows);
          break;
      }
    } catch (const NumericalFailure& e) {
      // Nothing of this stage is written: the states saved before it stay as they are.
      throw NumericalFailure(
          fmt::format("{}: state {} ({}): {}; nothing of this state was saved, the run file "
                      "keeps its {} earlier state(s)",
                      path, out.states, stage.label, e.what(), out.states));
    } catch (const Interrupted& e) {
      throw Interrupted(e.signal(), fmt::format("{}: {} during state {} ({}); the run file keeps its {} earlier "
                                                "state(s): run the same command again to resume from there",
                                                path, e.what(), out.states, stage.label, out.states));
    } catch (const CellTooSmall& e) {
      // The scene check of N assumes no disk packing beyond 0.9069; large overlaps (P near K_N)
      // pack denser, and the cell of a small sample then shrinks below the neighbor cutoff.
      throw SceneError(
          fmt::format("{}: state {} ({}): sample.N = {} is too small for this run: {}; allowed: a "
                      "larger sample.N; nothing of this state was saved",
                      path, out.states, stage.label, scene.sample.n, e.what()));
    }
    (k < first_program_stage(plan) ? out.preparation_seconds : out.program_seconds) += rec.wall_seconds;
    const SavedState saved{scene, path, out.states, stage, rec};
    StateAttachments attached;
    for (size_t q = 0; q < cb.observers.size(); ++q)
      observe(q, [&](StateObserver& o) { o.before_save(saved, attached); });
    const auto written = Clock::now();
    if (!file_exists) {  // created with its first state: a sample refused at its start leaves no file
      std::error_code ec;
      std::filesystem::create_directories(scene.output.directory, ec);
      if (ec) throw OutputError(scene.output.directory + ": the output folder cannot be created: " + ec.message());
      RunFile::create(path, scene.text, fmt::format("{}_s{}", sample_type_name(id.type), id.seed));
      file_exists = true;
    }
    // The state and what the observers attached to it: one rewrite.
    RunFile::append(path, rec, rows, attached.moduli ? &*attached.moduli : nullptr);
    out.output_seconds += seconds_since(written);
    for (size_t q = 0; q < cb.observers.size(); ++q) observe(q, [&](StateObserver& o) { o.after_save(saved); });
    ++out.states;
    if (cb.stage_done) cb.stage_done(stage, rec);
    // A path state that fails is the path's measured end, not the sample's failure.
    if (!rec.equilibrated && !stage.on_path && scene.program.stop_on_failure) {
      out.failed = true;
      out.message = fmt::format("state {} ({}) missed its goal within its budget", out.states - 1, stage.label);
      return out;
    }
    const int after = next_stage(plan, rec);
    state = std::move(rec.state);
    state_stage = k;
    k = after;
  }
  out.complete = true;
  for (size_t q = 0; q < cb.observers.size(); ++q)
    observe(q, [&](StateObserver& o) {
      const std::string failed = o.sample_complete(scene, path);
      if (!failed.empty()) out.message += (out.message.empty() ? "" : "; ") + failed;
    });
  return out;
}

}  // namespace cohdem
