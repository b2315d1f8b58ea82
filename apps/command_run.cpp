// `cohdem run SCENE`: prepares the sample, compresses it under stress control to the target
// pressure and equilibrates it, saving states to the run file; resumes a run file left behind.
#include <fmt/core.h>

#include <cmath>
#include <exception>
#include <filesystem>

#include "commands.hpp"
#include "host/random_sample.hpp"
#include "host/run_file.hpp"
#include "host/scene.hpp"
#include "host/simulation.hpp"

namespace cohdem::app {
namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitNotEquilibrated = 3;

double reduced_pressure(const Scene& s, double p) {
  return s.material.f0 > 0 ? p * s.grains.d_max / s.material.f0 : p / s.material.k_n;
}
const char* pressure_name(const Scene& s) { return s.material.f0 > 0 ? "P*" : "P/K_N"; }

void print_plan(const Scene& s, const std::string& out, bool resume) {
  const ContactParams c = s.contact_params();
  fmt::print("scene {}: {} sample, N = {}, phi = {}, seed {}\n", s.source, s.sample.type, s.sample.n,
             s.sample.phi, s.sample.seed);
  if (c.f0 > 0) {
    fmt::print("  material: kappa = a K_N/F0 = {:.4g}, K_T/K_N = {:.3g}, mu = {}, e_N = {} (zeta {:.4f}), "
               "D0/a = {:.3g}, K_R/(K_N a^2) = {:.3g}, mu_R/a = {:.3g}\n",
               s.grains.d_max * c.k_n / c.f0, c.k_t / c.k_n, c.mu, s.material.e_n, c.zeta,
               c.d0 / s.grains.d_max, c.k_r / (c.k_n * s.grains.d_max * s.grains.d_max), c.mu_r / s.grains.d_max);
  } else {
    fmt::print("  material: cohesionless, K_N = {:.4g}, K_T/K_N = {:.3g}, mu = {}, e_N = {}, mu_R/a = {:.3g}\n",
               c.k_n, c.k_t / c.k_n, c.mu, s.material.e_n, c.mu_r / s.grains.d_max);
  }
  const double t0 = s.inertial_time();
  fmt::print("  program: {} to {} = {:.4g} (P = {:.4g}), budget {} T0 = {:.4g} (T0 = {:.4g})\n", s.program.type,
             pressure_name(s), reduced_pressure(s, s.program.pressure), s.program.pressure,
             s.program.max_time, s.program.max_time * t0, t0);
  fmt::print("  numerics: dt = {:.4g} ({} sqrt(m_min/K_N); stability estimate {:.3g}), I_a = {}, skin {} a, "
             "at most {:.3g} steps\n",
             s.time_step(), s.numerics.dt_fraction, stable_dt_fraction(s.material, s.grains),
             s.numerics.inertia_number, s.numerics.skin, s.program.max_time * t0 / s.time_step());
  fmt::print("  output: {}{}\n", out, resume ? " (exists: the run resumes from its last state)" : "");
}

void print_progress(const Scene& s, const Progress& p) {
  fmt::print(stderr,
             "[run] t = {:.4g} T0 | {} = {:.4g} | Phi = {:.4f} | KE/grain = {:.3g} | max unbalance = {:.3g} | "
             "{:.0f} s elapsed, at most {:.0f} s left (budget)\n",
             p.time / s.inertial_time(), pressure_name(s), reduced_pressure(s, p.pressure), p.phi,
             p.kinetic_per_grain, p.max_force, p.elapsed_wall, p.eta_wall);
}

}  // namespace

int run_command(const RunOptions& options) {
  Scene scene;
  try {
    scene = load_scene(options.scene_path);
  } catch (const SceneError& e) {
    fmt::print(stderr, "cohdem: {}\n", e.what());
    return kExitBadInput;
  }
  const std::string out = options.output.empty() ? scene.output.file : options.output;
  const bool resume = std::filesystem::exists(out);
  print_plan(scene, out, resume);
  if (options.check_only) return 0;

  try {
    SystemState start;
    bool has_forces = false;
    if (resume) {
      const int n = RunFile::state_count(out);
      if (RunFile::scene_text(out) != scene.text) {
        fmt::print(stderr, "cohdem: {} was written by another scene; choose another output file\n", out);
        return kExitBadInput;
      }
      if (n == 0) throw std::runtime_error(out + " holds no state to resume from");
      const StateRecord last = RunFile::read_state(out, n - 1);
      if (last.equilibrated) {
        fmt::print("{}: already complete ({} states, last: {})\n", out, n, last.label);
        return 0;
      }
      fmt::print("resuming from state {} ({}), t = {:.6g}\n", n - 1, last.label, last.state.time);
      start = last.state;
      has_forces = true;
    } else {
      start = random_sample(scene.grains, scene.sample.n, scene.sample.phi, scene.sample.seed);
      start.pressure = scene.program.pressure;
    }

    Simulation sim(scene, start, has_forces);
    sim.set_cell_control(stress_control_for(scene, scene.program.pressure));
    if (!resume) {
      const auto parent = std::filesystem::path(out).parent_path();
      if (!parent.empty()) std::filesystem::create_directories(parent);
      RunFile::create(out, scene.text);
      RunFile::append(out, StateRecord{sim.snapshot(), "initial", false, {}, 0.0}, {});
    }

    const EquilibriumCriterion criterion = criterion_for(scene, scene.program.pressure, true);
    const double budget = scene.program.max_time * scene.inertial_time() - sim.time();  // resumed runs
    const RelaxResult r = sim.relax(criterion, std::max(0.0, budget), scene.numerics.check_every,
                                    [&](const Progress& p) { print_progress(scene, p); },
                                    scene.output.progress_seconds);
    const EquilibriumCheck& c = r.last_check;
    StateRecord rec{sim.snapshot(),
                    fmt::format("{}={:.6g}", pressure_name(scene), reduced_pressure(scene, scene.program.pressure)),
                    r.equilibrated, EquilibriumFlags{c.force, c.moment, c.stress, c.kinetic}, r.wall_seconds};
    RunFile::append(out, rec, sim.take_timeseries());
    fmt::print("{} after {:.4g} T0 ({} steps, {:.1f} s): Phi = {:.5f}, z = {:.4f}, sigma = ({:.6g}, {:.6g}), "
               "max force {:.3g}, max moment {:.3g}, KE/grain {:.3g}\n",
               r.equilibrated ? "equilibrated" : "NOT equilibrated", r.simulated_time / scene.inertial_time(),
               r.steps, r.wall_seconds, sim.solid_fraction(), sim.coordination(), sim.stress()[0][0],
               sim.stress()[1][1], c.max_force, c.max_moment, c.kinetic_per_grain);
    fmt::print("saved to {}\n", out);
    if (!r.equilibrated) {
      fmt::print(stderr, "cohdem: the time budget was spent before equilibrium; criteria not met: {}\n", c.failed());
      return kExitNotEquilibrated;
    }
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "cohdem: {}\n", e.what());
    return 1;
  }
}

}  // namespace cohdem::app
