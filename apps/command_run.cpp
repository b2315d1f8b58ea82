// `cohdem run SCENE`: every sample of the scene's campaign through its preparation and loading
// program, each equilibrium state saved as it is reached; resumes run files left behind; writes
// the campaign summary.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <utility>

#include "campaign_workers.hpp"
#include "cli_checks.hpp"
#include "commands.hpp"
#include "core_count.hpp"
#include "ensemble.hpp"
#include "exit_codes.hpp"
#include "exit_status.hpp"
#include "host/dynamics/interruption.hpp"
#include "host/dynamics/lockstep.hpp"
#include "host/io/run_file.hpp"
#include "host/protocol/campaign.hpp"
#include "host/protocol/remaining_estimate.hpp"
#include "host/protocol/sample_file.hpp"
#include "host/protocol/sample_run.hpp"
#include "host/scene/scene.hpp"
#include "kernels/batched_launch.hpp"
#include "kernels/team_size_choice.hpp"
#include "output_lock.hpp"
#include "state_observers.hpp"
#include "stop_signals.hpp"

namespace cohdem::app {
namespace {

struct RunOptions {
  std::string scene_path;
  std::string output;  // overrides [output] directory when not empty
  bool check_only = false;
  int jobs = 0;           // worker processes; 0: one per idle core, up to the samples
  int batch = 0;          // samples stepped together in one process; 0: the build's default
  int sample_index = -1;  // a worker's one sample (campaign index); -1: the whole campaign
};

// "force, kinetic": the criteria of MODEL.md section 5 that did not hold at the end of the budget.
std::string unmet_criteria(const EquilibriumFlags& c) {
  std::string out;
  for (const auto& [held, name] :
       {std::pair{c.force, "force"}, {c.moment, "moment"}, {c.stress, "stress"}, {c.kinetic, "kinetic"}})
    if (!held) out += (out.empty() ? "" : ", ") + std::string(name);
  // The budget can end between two checks, on a step where all of them hold.
  return out.empty() ? "none at the last step, which was not a check" : out;
}

std::string type_list(const Scene& s) {
  std::string out;
  for (SampleType t : s.sample.types) out += (out.empty() ? "" : ", ") + std::string(sample_type_name(t));
  return out;
}

// The numerical aids of the relaxations and what they were measured to change (docs/ACCURACY.md),
// so that a user sees the trade before a run.
std::string aids_line(const Scene& s) {
  const NumericsSpec& n = s.numerics;
  std::string out;
  if (n.local_damping <= 0.0) {
    out =
        "none: Newton's equations with the model's law (the reference of docs/ACCURACY.md; for type 1 with "
        "rolling resistance and type 2, relaxations can ring for thousands of T0)";
  } else if (n.local_damping_settle_time > 0.0) {
    out = fmt::format(
        "local damping {} once the contacts have held for {} T0; measured at the shipped 0.3 and 5 T0 "
        "(docs/ACCURACY.md, N = 1400): Phi as the undamped dynamics, z within 0.004 but for type 1 "
        "without rolling resistance (0.041 +- 0.010 lower, z0 0.08 higher)",
        n.local_damping, n.local_damping_settle_time);
  } else {
    out = fmt::format(
        "local damping {} from the start of each relaxation: measured to bias the states "
        "(docs/ACCURACY.md: Phi 0.014 to 0.05 below the undamped dynamics at the first state)",
        n.local_damping);
  }
  if (s.material.tangential_damping > 0.0 || s.material.rolling_damping > 0.0) {
    out += "; optional dashpots on (not the model's law; Phi +0.005 +- 0.002 for type 1)";
  }
  return out;
}

void print_plan(const Scene& s, const std::vector<SampleId>& samples) {
  const ContactParams c = s.contact_params();
  fmt::print("scene {}: {} sample(s) of N = {} ({}; seeds {} to {}), {}\n", s.source, samples.size(), s.sample.n,
             type_list(s), s.sample.seed, s.sample.seed + s.sample.samples - 1,
             s.sample.from.empty() ? fmt::format("Phi_I = {}", s.sample.phi) : "from " + sample_file_path(s));
  if (c.f0 > 0) {
    fmt::print(
        "  material: kappa = a K_N/F0 = {:.4g}, K_T/K_N = {:.3g}, mu = {}, e_N = {} (zeta {:.4f}), "
        "D0/a = {:.3g}, K_R/(K_N a^2) = {:.3g}, mu_R/a = {:.3g}\n",
        s.grains.d_max * c.k_n / c.f0, c.k_t / c.k_n, c.mu, s.material.e_n, c.zeta, c.d0 / s.grains.d_max,
        c.k_r / (c.k_n * s.grains.d_max * s.grains.d_max), c.mu_r / s.grains.d_max);
  } else {
    fmt::print("  material: cohesionless, K_N = {:.4g}, K_T/K_N = {:.3g}, mu = {}, e_N = {}, mu_R/a = {:.3g}\n", c.k_n,
               c.k_t / c.k_n, c.mu, s.material.e_n, c.mu_r / s.grains.d_max);
  }
  for (SampleType t : s.sample.types) {
    const std::vector<Stage> plan = sample_plan(s, t);
    // The preparation's readings (docs/VALIDATION.md): how the type-2 agitation and the gas move.
    std::string start;
    if (t == SampleType::type2)
      start = fmt::format(" (agitation V0 = {} V*, {})", s.sample.v0,
                          s.sample.agitate_rotation ? "translation and rotation" : "translation only");
    if (t == SampleType::cohesionless)
      start = s.sample.gas_v0 > 0 ? fmt::format(" (a gas, V0 = {} a / T0)", s.sample.gas_v0) : " (from rest)";
    fmt::print("  {}: {}{} states: {} ... {}{}\n", sample_type_name(t),
               s.path.type == PathSpec::Type::none ? "" : "up to ", plan.size(),
               plan[first_program_stage(plan)].label, plan.back().label, start);
  }
  fmt::print("  program: {} = {:.4g} to {:.4g}, {} steps per decade{}, budget {} T0 per state\n", s.pressure_name(),
             s.reduced_pressure(s.program.pressure), s.reduced_pressure(s.program.max_pressure),
             s.program.steps_per_decade, s.program.decompress ? ", then back down" : "", s.program.max_time);
  if (s.path.type != PathSpec::Type::none) {
    const PathSpec& path = s.path;
    std::string from = "from the program's last state";
    if (!path.at.empty()) {
      from = fmt::format("from the compression states at {} =", s.pressure_name());
      for (double p : path.at) from += fmt::format(" {:.4g}", s.reduced_pressure(p));
    }
    std::string directions;
    if (path.type == PathSpec::Type::probe)
      for (double theta : path.directions) directions += fmt::format("{}{:g}", directions.empty() ? ", directions " : " ", theta);
    fmt::print("  path: {} {}{}{}, {:g} p0 a state to {:g} p0; failed past a strain of {:g}\n", path_type_name(path.type),
               from, path.ocr > 1 ? fmt::format(" unloaded to OCR {:g}", path.ocr) : "", directions, path.step, path.max,
               path.failure_strain);
  }
  fmt::print("  numerics: dt = {:.4g} ({} sqrt(m_min/K_N); stability estimate {:.3g}), I_a = {}, skin {} a\n",
             s.time_step(), s.numerics.dt_fraction, stable_dt_fraction(s.material, s.grains), s.numerics.inertia_number,
             s.numerics.skin);
  fmt::print("  aids: {}\n", aids_line(s));
  fmt::print("  output: {}/\n", s.output.directory);
}

std::string seconds(double s) {
  if (!std::isfinite(s)) return "?";
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

// An estimate of the wall seconds a task takes in all (remaining_estimate.hpp), against the
// `elapsed` seconds it has run, in words.
std::string estimate_left(double total, double elapsed) {
  if (!std::isfinite(total)) return "no estimate yet";
  if (total < elapsed) return fmt::format("past its estimate of {}", seconds(total));
  return fmt::format("about {} left (estimate)", seconds(total - elapsed));
}

// Whether any sample of the campaign has a run file: a campaign whose every sample was refused
// before its first state (the preparation could not reach sample.phi) writes no summary either.
bool any_run_file(const Scene& scene) {
  for (const SampleId& id : campaign_samples(scene))
    if (RunFile::present(sample_file(scene, id))) return true;
  return false;
}

// The campaign summary (campaign.csv, campaign.h5) from the run files as they are now, said on
// its own line each time it is written.
void write_summary(const Scene& scene) {
  const std::string csv = write_campaign_summary(scene, campaign_rows(scene));
  fmt::print("campaign summary: {} (and campaign.h5)\n", csv);
}

// The samples `indices` of the campaign in this process, `batch` at a time stepped together
// (host/dynamics/lockstep.hpp), in turn when `batch` is 1. `worker`: this process is one of a
// campaign's workers (campaign_workers.hpp), which leaves the campaign's clock and summary to the
// process that started it; `summary`: this process writes the summary between its samples (a
// campaign killed outright keeps one of every sample finished), run_command once after the last.
int run_here(const Scene& scene, const std::vector<SampleId>& samples, const std::vector<int>& indices, bool worker,
             bool summary, int batch) {
  try {
    std::map<SampleType, std::vector<Stage>> plans;
    for (SampleType t : scene.sample.types) plans[t] = sample_plan(scene, t);
    // The campaign's estimate over this process's samples, `slot[k]` the place of sample k in it.
    std::vector<PlannedSample> planned;
    std::map<int, int> slot;
    for (const int k : indices) {
      const std::string path = sample_file(scene, samples[k]);
      const int saved = RunFile::present(path) ? RunFile::state_count(path) : 0;
      slot[k] = int(planned.size());
      planned.push_back({samples[k].type, plans.at(samples[k].type), saved});
    }
    RemainingEstimate estimate(std::move(planned), batch);
    bool any_failed = false;
    int stopped_by = 0;  // the signal that stopped a sample
    int ended = 0;       // samples of `indices` run to their end or their stop
    const auto run_one = [&](int k, Lockstep* lockstep) {
      const SampleId& id = samples[k];
      const std::string name = fmt::format("{}_s{}", sample_type_name(id.type), id.seed);
      int stages_run = 0;
      const std::string path = sample_file(scene, id);
      SampleCallbacks cb;
      cb.resumed = [&](int saved) { fmt::print("{}: resumed from state {}\n", path, saved - 1); };
      cb.lockstep = lockstep;
      cb.progress_seconds = scene.output.progress_seconds;
      cb.observers = scene_observers(scene);
      cb.progress = [&](const StageProgress& p) {
        std::string what = p.clusters >= 0
                               ? fmt::format("{} clusters", p.clusters)
                               : fmt::format("{} = {:.4g}", scene.pressure_name(), scene.reduced_pressure(p.pressure));
        estimate.running(slot.at(k), p.stage, p.elapsed);
        const std::string campaign =
            worker ? "" : fmt::format(" | campaign: {}", estimate_left(estimate.campaign_seconds(), 0));
        fmt::print(stderr,
                   "[run] sample {}/{} {} | state {}/{} {} | t = {:.4g} T0 | {} | Phi = {:.4f} | KE/grain = {:.3g} | "
                   "unbalance = {:.3g} | state: {} elapsed, {}, at most {} (budget){}\n",
                   k + 1, samples.size(), name, p.stage + 1, p.stages, p.info->label, p.time, what, p.phi,
                   p.kinetic_per_grain, p.max_force, seconds(p.elapsed),
                   estimate_left(estimate.state_seconds(slot.at(k), p.stage), p.elapsed), seconds(p.budget_left),
                   campaign);
      };
      cb.stage_done = [&](const Stage& st, const StateRecord& r) {
        ++stages_run;
        estimate.finished(slot.at(k), r.stage, r.wall_seconds);
        const StateSummary& s = r.summary;
        fmt::print(
            "{} state {} {}: {} after {:.4g} T0 ({:.1f} s): Phi = {:.5f}, z = {:.4f} (z+ {:.3f}, z- {:.3f}, "
            "z0 {:.3f}), {} distant pairs\n",
            name, r.stage, st.label, r.equilibrated ? "done" : st.on_path ? "FAILED" : "GOAL MISSED",
            r.stage_time / scene.inertial_time_at(st.on_path ? st.scale_pressure : st.pressure), r.wall_seconds, s.phi, s.z, s.z_plus, s.z_minus,
            s.z_zero, s.distant);
        if (!r.equilibrated && st.on_path)
          fmt::print("{} state {} ({}): no equilibrium at this stress: {}; its path ends here\n", name, r.stage,
                     st.label,
                     r.path.strain > scene.path.failure_strain
                         ? fmt::format("strain {:.3g} past path.failure_strain = {}", r.path.strain,
                                       scene.path.failure_strain)
                         : fmt::format("not within {} T0", scene.program.max_time));
        else if (!r.equilibrated && st.kind == Stage::Kind::relax)
          fmt::print(stderr, "cohdem: {} state {} ({}) NOT equilibrated within {} T0 (criteria not met: {}){}\n", name,
                     r.stage, st.label, scene.program.max_time, unmet_criteria(r.criteria),
                     scene.program.stop_on_failure ? "; the sample stops here" : "; going on");
        std::fflush(stdout);
      };
      SampleOutcome out;
      try {
        out = run_sample(scene, id, cb);
      } catch (const Interrupted& e) {
        fmt::print(stderr, "cohdem: {}\n", e.what());
        stopped_by = e.signal();
        return;
      }
      if (stages_run > 0) {
        double total = out.preparation_seconds + out.program_seconds + out.output_seconds;
        std::string observers;
        for (const auto& [what, seconds] : out.observer_seconds) {
          total += seconds;
          observers += fmt::format(", {} {:.1f} s", what, seconds);
        }
        fmt::print("{}: wall time {:.1f} s: preparation {:.1f} s, loading program {:.1f} s, output {:.1f} s{}\n", name,
                   total, out.preparation_seconds, out.program_seconds, out.output_seconds, observers);
        if (const std::string sizes = team_size_summary(); !sizes.empty()) fmt::print("{}: {}\n", name, sizes);
      }
      if (out.complete) {
        fmt::print("{}: {}complete, {} states\n", path, stages_run == 0 ? "already " : "", out.states);
        // What an observer could not do at the end (the plots), its states saved all the same.
        if (!out.message.empty()) fmt::print(stderr, "cohdem: {}: {}\n", path, out.message);
      } else if (out.failed) {
        any_failed = true;
        fmt::print(stderr, "cohdem: {}: {}\n", path, out.message);
      }
      estimate.abandon(slot.at(k));  // done, or stopped: no more to do
      // Only a sample that saved a state here changes the summary.
      ++ended;
      if (summary && stages_run > 0 && ended < int(indices.size()) && any_run_file(scene)) write_summary(scene);
    };
    for (size_t first = 0; first < indices.size() && stopped_by == 0; first += size_t(batch)) {
      const size_t last = std::min(indices.size(), first + size_t(batch));
      if (last - first == 1) {
        run_one(indices[first], nullptr);
        continue;
      }
      Lockstep lockstep;
      std::vector<std::function<void()>> jobs;
      for (size_t q = first; q < last; ++q) jobs.push_back([&, q] { run_one(indices[q], &lockstep); });
      lockstep.run(jobs);
      // The share of the batch's time its launches had: the rest the samples' own work, in turn.
      if (lockstep.run_seconds() > 0.0)
        fmt::print("batch of {} samples: {:.1f} s, {:.1f}% of it in the launches, {:.1f}% in the samples' own work "
                   "between them (first forces, state writes, moduli, analysis)\n",
                   last - first, lockstep.run_seconds(), 100.0 * lockstep.launch_seconds() / lockstep.run_seconds(),
                   100.0 * (1.0 - lockstep.launch_seconds() / lockstep.run_seconds()));
    }
    if (stopped_by != 0) return stopped_by == SIGTERM ? kExitTerminated : kExitInterrupted;
    return any_failed ? kExitNotEquilibrated : kExitSuccess;
  } catch (const std::exception& e) {
    // A status, not an exception, leaves this process's share: the campaign summary and the
    // ensemble's agreement on one status come after (exit_status.hpp maps it: a NaN 4, a scene
    // the preparation cannot use or a run file to resume that cannot be read 2, a full disk 1).
    return report_error(e);
  }
}

// How this process runs its share of the campaign: in itself on `threads` threads (jobs = 1),
// `batch` samples stepped together, or in `jobs` worker processes of `threads` threads each, one
// sample each at a time.
struct Layout {
  int jobs = 1, threads = 0, batch = 1;
  bool capped = false;  // fewer threads than free cores: the samples are too small for more
};

// At most one thread per this many disks stepped together, unless the user chose the thread
// count. On the team path (kernels/team_steps.hpp) a lone sample of 1400 disks ran the default
// scene 1.68 times faster on 2 threads than on 1 (3 min 39 s against 6 min 8 s, the same states),
// and `cohdem bench` measured 1.76x; smaller samples are not measured, so the cap stays at half
// the default scene's sample (docs/PERFORMANCE.md, "Threads per sample").
constexpr int kDisksPerThread = 700;

// Samples stepped together by default: on a GPU, all of them (a sample of N = 1400 alone leaves
// most of the device idle; the team path takes any number in one launch, a thread block each:
// kernels/team_steps.hpp); on CPU cores one, since worker processes use the cores as well there
// (docs/PERFORMANCE.md, "Batched samples", "The team path").
int default_batch(int samples) {
#if defined(KOKKOS_ENABLE_CUDA)
  return std::max(1, samples);
#else
  (void)samples;
  return 1;
#endif
}

// --jobs, --batch and --threads as given; what is left open fills the cores this process may use
// (the idle ones, or under MPI its share of the node's): a batch runs in this process on all of
// them; otherwise one sample per core first, then threads up to one per kDisksPerThread disks.
Layout choose_layout(const RunOptions& o, const GlobalOptions& global, const Ensemble& ensemble, int samples,
                     int disks) {
  const int cores = ensemble.mpi ? std::max(1, usable_cores() / ensemble.ranks_on_node) : idle_cores_noted();
  const int given = threads_given(global) ? cpu_threads(global) : 0;
  Layout l;
  l.batch = std::min(samples, o.batch > 0 ? o.batch : (o.jobs > 1 ? 1 : default_batch(samples)));
  if (l.batch > 1) {
    l.jobs = 1;
  } else {
    l.jobs = std::clamp(o.jobs > 0 ? o.jobs : cores / std::max(1, given), 1, samples);
  }
  const int stepped = disks * l.batch;
  l.threads = given > 0 ? given : std::clamp(cores / l.jobs, 1, std::max(1, stepped / kDisksPerThread));
  l.capped = given == 0 && l.threads < cores / l.jobs;
  return l;
}

int run_command(const RunOptions& options, const GlobalOptions& global, const Ensemble& ensemble,
                const std::string& self) {
  catch_stop_signals();
  Scene scene = load_scene(options.scene_path);  // a SceneError is reported by main (exit_status.hpp)
  // A sample file is read now: a bad one is refused before anything runs (with --check too), and
  // its disk count is the scene's N from here on.
  if (!scene.sample.from.empty()) scene.sample.n = sample_from_file(scene).particles.size();
  if (!options.output.empty()) scene.output.directory = options.output;
  if (const std::string problem = output_folder_problem(scene.output.directory); !problem.empty())
    throw BadInput(fmt::format("{} = '{}': {}", options.output.empty() ? "scene output.directory" : "--output",
                               scene.output.directory, problem));
  const std::vector<SampleId> samples = campaign_samples(scene);
  if (options.sample_index >= 0) {  // a worker of a campaign (campaign_workers.hpp)
    if (options.sample_index >= int(samples.size()))
      throw BadInput(fmt::format("--sample-index {}: the scene's campaign has {} sample(s) (0 to {})",
                                 options.sample_index, samples.size(), samples.size() - 1));
    // Whole lines, so that the workers' lines do not cut into each other's.
    std::setvbuf(stdout, nullptr, _IOLBF, 1 << 16);
    return with_kokkos(global, [&] { return run_here(scene, samples, {options.sample_index}, true, false, 1); });
  }
  // This rank's share: the samples k, k + K, ... (ensemble.hpp).
  std::vector<int> mine;
  for (int k = ensemble.rank; k < int(samples.size()); k += ensemble.size) mine.push_back(k);
  if (options.batch > 1 && options.jobs > 1)
    throw BadInput(fmt::format(
        "--jobs {} and --batch {}: choose one: samples in worker processes (--jobs), or stepped together in this "
        "process (--batch)",
        options.jobs, options.batch));
  const Layout layout = choose_layout(options, global, ensemble, std::max<int>(1, mine.size()), scene.sample.n);
  const bool lead = ensemble.rank == 0;
  if (lead) {
    print_plan(scene, samples);
    const std::string ranks = ensemble.size > 1 ? fmt::format("{} MPI ranks, each ", ensemble.size) : "";
    if (layout.jobs > 1)
      fmt::print("  processes: {}{} worker processes of {} thread(s), one sample each at a time\n", ranks, layout.jobs,
                 layout.threads);
    else
      fmt::print("  processes: {}{} thread(s), {}{}\n", ranks, layout.threads,
                 layout.batch > 1 ? fmt::format("{} samples stepped together", layout.batch) : "one sample at a time",
                 layout.capped ? fmt::format(" (N = {}: at most one thread per {} disks stepped together; --threads "
                                             "chooses)",
                                             scene.sample.n, kDisksPerThread)
                               : "");
  }
  if (options.check_only) return kExitSuccess;
  std::fflush(stdout);
  // One writer per output folder (output_lock.hpp): rank 0 holds the lock for the ensemble, and
  // every rank stops when it could not be taken.
  OutputLock lock;
  const std::string held = lead ? lock.acquire(scene.output.directory) : "";
  if (!held.empty()) fmt::print(stderr, "cohdem: {}\n", held);
  const int lock_status = ensemble_worst_exit(ensemble, held.empty() ? kExitSuccess : kExitBadInput);
  if (lock_status != kExitSuccess) return lock_status;

  int status = kExitSuccess;
  if (layout.jobs == 1) {
    GlobalOptions here = global;
    here.threads = layout.threads;
    status = with_kokkos(here, [&] { return run_here(scene, samples, mine, false, lead, layout.batch); });
  } else {
    try {
      WorkerPlan plan{self, {"run", options.scene_path, "-o", scene.output.directory}, layout.threads, layout.jobs};
      int finished = 0;
      double worker_seconds = 0;
      run_workers(plan, mine, [&](const WorkerEnd& end) {
        const SampleId& id = samples[end.sample];
        const std::string name = fmt::format("{}_s{}", sample_type_name(id.type), id.seed);
        ++finished;
        worker_seconds += end.seconds;
        status = worse_exit(status, end.status);
        if (end.signal != 0)
          fmt::print(stderr, "cohdem: the worker of {} was killed by signal {}; its run file resumes as it is\n", name,
                     end.signal);
        else if (end.status == 127)
          fmt::print(stderr, "cohdem: the worker of {} could not start {}\n", name, self);
        // At most: the samples left, at the pace of those done, `jobs` at a time.
        const int left = int(mine.size()) - finished;
        fmt::print("campaign: {} of {} samples finished ({} after {:.1f} s, status {}){}\n", finished, mine.size(),
                   name, end.seconds, end.status,
                   left > 0 ? fmt::format(", about {} left (estimate)",
                                          seconds(worker_seconds / finished * left / layout.jobs))
                            : "");
        std::fflush(stdout);
        if (lead && left > 0 && any_run_file(scene)) write_summary(scene);  // the last: below
      });
    } catch (const std::exception& e) {
      status = worse_exit(status, report_error(e));
    }
  }
  ensemble_barrier(ensemble);  // every rank's samples are done: the summary covers them all
  // A run file refused as damaged leaves every file as it was, the summary included.
  if (lead && any_run_file(scene) && status != kExitBadInput) {
    try {
      write_summary(scene);
    } catch (const std::exception& e) {  // a damaged run file was reported by its sample already
      status = worse_exit(status, report_error(e, "campaign summary not written: "));
    }
  }
  return ensemble_worst_exit(ensemble, status);
}

}  // namespace

Subcommand add_run_command(CLI::App& app, const GlobalOptions& global, const Ensemble& ensemble,
                           const std::string& self) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "run a scene: prepare the sample, apply the loading program");
  cmd->add_option("scene", o->scene_path, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "folder of the run files (default: the scene's [output] directory)")
      ->check(folder_to_write());
  cmd->add_flag("--check", o->check_only, "validate the scene and print the plan, write nothing");
  cmd->add_option("-j,--jobs", o->jobs,
                  "samples run at once, each in its own process (default: one per idle core, up to the samples; "
                  "under MPI, per rank)")
      ->check(whole_in(1, kMaxThreads));
  cmd->add_option("--batch", o->batch,
                  "samples stepped together in this process, their kernels in shared launches (default: "
                  "1 on CPU cores, all of them on a GPU)")
      ->check(whole_in(1, 1 << 20));
  // A worker process of a campaign: not for users (no help line).
  cmd->add_option("--sample-index", o->sample_index)->check(whole_index())->group("");
  return {cmd, [o, &global, &ensemble, self] { return run_command(*o, global, ensemble, self); }};
}

}  // namespace cohdem::app
