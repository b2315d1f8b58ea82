// `cohdem bench`: particle-steps per second of the step kernels on the peer benchmark states,
// for several sizes, workloads and thread counts. Each measurement runs in a child process,
// since Kokkos fixes its thread count once per process. `--moduli` and `--render` time the
// host-side work instead (bench/moduli_bench.cpp, bench/render_bench.cpp).
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "bench/bench_options.hpp"
#include "bench/lammps_data.hpp"
#include "bench/workloads.hpp"
#include "cli_checks.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "exit_status.hpp"
#include "kernels/dem_core.hpp"
#include "kernels/spatial_order.hpp"
#include "kernels/team_size_choice.hpp"
#include "kernels/team_steps.hpp"

namespace cohdem::app {
namespace {

int run_child(const BenchOptions& o) {
  const PeerState peer = peer_state(o.data_dir, o.child_state, o.child_n);
  const ContactParams params = workload_params(o.child_state);
  // `child_batch` copies of the state stepped together (DemCore::step_together), as a batched
  // campaign steps its samples.
  std::vector<std::unique_ptr<DemCore>> cores;
  // Stored along a Hilbert curve, as the engine stores the samples it prepares (LAMMPS likewise
  // sorts its atoms spatially, every 1000 steps by default).
  const ParticleSnapshot sorted = reordered(peer.particles, hilbert_order(peer.particles, peer.length));
  PeriodicCell cell;
  cell.length[0] = peer.length[0];
  cell.length[1] = peer.length[1];
  for (int b = 0; b < o.child_batch; ++b) {
    cores.push_back(std::make_unique<DemCore>(params, NeighborSettings{params.f0 > 0 ? params.d0 : 0.0, 0.1, 1.0}));
    DemCore& core = *cores.back();
    copy_to_device(sorted, core.particles());
    core.set_local_damping(o.local_damping);
    if (o.scalar_pairs) core.set_pair_loop(PairLoop::kScalar);
    core.evaluate(cell);
  }
  const double dt = 0.05 * std::sqrt(0.25 / params.k_n);  // the peer's time step
  std::vector<StepRequest> requests(cores.size());
  const auto step_all = [&] {
    for (size_t b = 0; b < cores.size(); ++b) {
      requests[b].core = cores[b].get();
      requests[b].dt = dt;
      requests[b].mid = requests[b].after = cell;
    }
    DemCore::step_together(requests);
  };
  const bool team = o.child_path == "team";
  // The rate of a team of all the threads asked for, not of the team size the launches' timing
  // would choose (kernels/team_size_choice.hpp).
  if (team) fix_team_size(ExecSpace().concurrency());
  // `steps` steps of each sample, on the path measured: the team path launches up to
  // kTeamLaunchSteps of them at a time (the default check interval), in a fixed cell.
  constexpr int kTeamLaunchSteps = 100;
  const auto run_steps = [&](int steps) {
    if (!team) {
      for (int k = 0; k < steps; ++k) step_all();
      return;
    }
    std::vector<int> left(cores.size(), steps);
    std::vector<TeamRequest> launch;
    std::vector<int> member;
    for (;;) {
      launch.clear();
      member.clear();
      for (size_t b = 0; b < cores.size(); ++b) {
        if (left[b] == 0) continue;
        TeamRequest q;
        q.core = cores[b].get();
        q.dt = dt;
        q.max_steps = std::min(left[b], kTeamLaunchSteps);
        q.control = CellControlSettings::fixed();
        q.cell.length[0] = cell.length[0];
        q.cell.length[1] = cell.length[1];
        launch.push_back(q);
        member.push_back(int(b));
      }
      if (launch.empty()) return;
      DemCore::step_in_teams(launch);
      for (size_t q = 0; q < launch.size(); ++q) {
        left[member[q]] -= launch[q].steps_done;
        if (launch[q].stop == TeamStop::kRebuild) {  // rebuilt and finished on the device-wide path
          std::vector<StepRequest> one{finishing_step(launch[q])};
          DemCore::step_together(one);
          requests[member[q]].totals = one[0].totals;
          --left[member[q]];
        } else {
          requests[member[q]].totals = launch[q].totals;
        }
      }
    }
  };
  run_steps(500);  // warm-up
  const DemCore& first = *cores.front();
  const int builds_before = first.neighbor_list().builds();
  std::vector<double> blocks;
  for (int r = 0; r < o.repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    run_steps(o.steps);
    Kokkos::fence();
    blocks.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(blocks.begin(), blocks.end());
  const double best = blocks.front(), median = blocks[blocks.size() / 2];
  const double steps = double(o.child_n) * o.child_batch * o.steps;
  std::printf("RESULT %s %s %d %d %d %d %.6f %.6e %.6e %d %.4f %d\n", o.child_path.c_str(), o.child_state.c_str(),
              o.child_n, o.child_batch, ExecSpace().concurrency(), o.steps, best, steps / best, steps / median,
              first.neighbor_list().builds() - builds_before, 2.0 * requests.front().totals.touching / o.child_n,
              first.contacts().size());
  return kExitSuccess;
}

// Each measurement in a child process (`self` is this program), one table row each.
int run_children(const BenchOptions& o, const std::string& self) {
  fmt::print(
      "cohdem bench: {} steps per measurement, best of {} (and median), dt = 0.05 sqrt(m_min/K_N), "
      "skin 0.1 a, local damping {}, backend {}, pair loop {}; path team: up to 100 steps per launch\n",
      o.steps, o.repeats, o.local_damping, ExecSpace::name(),
      pair_lanes_available() && !o.scalar_pairs ? "AVX-512 (8 lanes)" : "scalar");
  fmt::print("{:>6} {:>11} {:>6} {:>5} {:>7} {:>9} {:>15} {:>9} {:>9} {:>7} {:>8}\n", "path", "workload", "N", "batch",
             "threads", "seconds", "particle-steps/s", "median", "rebuilds", "z", "pairs");
  // Keyed by path and workload: batch 1 by threads, and by batch.
  std::map<std::tuple<std::string, std::string, int>, std::map<int, double>> rate;
  std::map<std::tuple<std::string, std::string, int, int>, std::map<int, double>> by_batch;
  std::map<std::tuple<std::string, int, int, int>, std::map<std::string, double>> by_path;
  for (const std::string& state : o.states) {
    for (const int n : o.sizes) {
      for (const int batch : o.batches) {
        for (const int th : o.thread_counts) {
          for (const std::string& path : o.paths) {
            std::string cmd = fmt::format(
                "'{}' --threads {} bench --child --child-n {} --child-state {} --child-batch {} --steps {} --repeats "
                "{} "
                "--local-damping {} --child-path {}",
                self, th, n, state, batch, o.steps, o.repeats, o.local_damping, path);
            cmd += fmt::format(" --data '{}'", o.data_dir);
            if (o.scalar_pairs) cmd += " --scalar-pairs";
            FILE* pipe = popen(cmd.c_str(), "r");
            if (!pipe) throw std::runtime_error("cannot start " + cmd);
            char buf[512];
            std::string result;
            while (std::fgets(buf, sizeof buf, pipe)) {
              if (std::string(buf).rfind("RESULT", 0) == 0) result = buf;
            }
            const int rc = pclose(pipe);
            if (rc != 0 || result.empty()) throw std::runtime_error("measurement failed: " + cmd);
            std::istringstream in(result.substr(7));
            std::string pa, st;
            int nn, bb, threads, steps, rebuilds, pairs;
            double seconds, ps, median, z;
            in >> pa >> st >> nn >> bb >> threads >> steps >> seconds >> ps >> median >> rebuilds >> z >> pairs;
            if (bb == 1) rate[{path, state, n}][threads] = ps;
            by_batch[{path, state, n, threads}][bb] = ps;
            by_path[{state, n, bb, threads}][path] = ps;
            fmt::print("{:>6} {:>11} {:>6} {:>5} {:>7} {:>9.3f} {:>15.4g} {:>9.4g} {:>9} {:>7.3f} {:>8}\n", pa, st, nn,
                       bb, threads, seconds, ps, median, rebuilds, z, pairs);
            std::fflush(stdout);
          }
        }
      }
    }
  }
  for (const auto& [key, rates] : by_batch) {
    if (rates.size() < 2 || !rates.count(1)) continue;
    std::string line;
    for (const auto& [b, ps] : rates) line += fmt::format(" B = {}: {:.2f}x", b, ps / rates.at(1));
    fmt::print("batch throughput over B = 1 ({}) {:>11} N = {:>6}, {} thread(s):{}\n", std::get<0>(key),
               std::get<1>(key), std::get<2>(key), std::get<3>(key), line);
  }
  for (const auto& [key, by_threads] : rate) {
    if (by_threads.count(1) && by_threads.count(2)) {
      fmt::print("2-thread speed-up {:>6} {:>11} N = {:>6}: {:.2f}x\n", std::get<0>(key), std::get<1>(key),
                 std::get<2>(key), by_threads.at(2) / by_threads.at(1));
    }
  }
  for (const auto& [key, paths] : by_path) {
    if (paths.count("team") && paths.count("device"))
      fmt::print("team path over device-wide {:>11} N = {:>6}, B = {}, {} thread(s): {:.2f}x\n", std::get<0>(key),
                 std::get<1>(key), std::get<2>(key), std::get<3>(key), paths.at("team") / paths.at("device"));
  }
  return kExitSuccess;
}

}  // namespace

Subcommand add_bench_command(CLI::App& app, const GlobalOptions& global, const std::string& self) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "throughput of the step kernels (particle-steps per second)");
  o->data_dir = default_data_dir();
  cmd->add_option("--data", o->data_dir, "folder of the LAMMPS peer states (stateA_N.data, stateB_N.data)")
      ->capture_default_str()
      ->check(CLI::ExistingDirectory);
  // Lists: comma-separated, each item checked on its own (an empty one too).
  const CLI::Validator size = whole_positive();
  add_list_option(cmd, "--sizes", o->sizes,
                  "comma-separated N: the peer states 1400, 5600, 10976, or tiled from them 98784, 113400, 889056, "
                  "1020600",
                  size);
  add_list_option(cmd, "--states", o->states, "comma-separated workloads: A, A-cohesive, B-cohesive",
                  CLI::IsMember(workload_names()));
  add_list_option(cmd, "--thread-counts", o->thread_counts, "comma-separated thread counts", whole_in(1, kMaxThreads));
  add_list_option(cmd, "--paths", o->paths,
                  "comma-separated stepping paths: team (many steps per launch, a team of threads per sample), "
                  "device (the device-wide kernels, a launch per phase of each step)",
                  CLI::IsMember({"team", "device"}));
  add_list_option(cmd, "--batch", o->batches,
                  "comma-separated numbers of samples stepped together (copies of the state, their kernels in "
                  "shared launches)",
                  whole_in(1, 1024));
  cmd->add_option("--steps", o->steps, "timed steps per measurement")->capture_default_str()->check(size);
  cmd->add_option("--repeats", o->repeats,
                  "timed blocks of --steps per measurement; the fastest and the median are reported "
                  "(a shared machine's noise)")
      ->capture_default_str()
      ->check(whole_in(1, 100));
  cmd->add_flag("--scalar-pairs", o->scalar_pairs,
                "the scalar pair loop even where the build has the AVX-512 one (to compare them)");
  cmd->add_option("--local-damping", o->local_damping,
                  "local damping lambda of the kicks, as in the relaxations of the shipped scenes (0.3)")
      ->capture_default_str()
      ->check(finite_in(0.0, 0.99));
  CLI::Option* moduli =
      cmd->add_flag("--moduli", o->moduli, "time the elastic moduli (stiffness matrix, CHOLMOD) instead");
  add_list_option(cmd, "--moduli-sizes", o->moduli_sizes,
                  "comma-separated N of the moduli benchmark "
                  "(peer states; 98784 and 113400: the 10976 one tiled 3 x 3, the 1400 one 9 x 9)",
                  size)
      ->needs(moduli);
  CLI::Option* render =
      cmd->add_flag("--render", o->render, "time the force-network pictures instead")->excludes(moduli);
  add_list_option(cmd, "--render-sizes", o->render_sizes, "comma-separated N of the rendering benchmark", size)
      ->needs(render);
  cmd->add_option("--render-width", o->render_width, "picture width in pixels")
      ->capture_default_str()
      ->check(whole_in(16, 16384))
      ->needs(render);
  // Child mode, for the measurements run_children starts.
  CLI::Option* child_n = cmd->add_option("--child-n", o->child_n)->group("")->check(size);
  cmd->add_option("--child-batch", o->child_batch)->group("")->check(whole_in(1, 1024));
  cmd->add_option("--child-path", o->child_path)->group("")->check(CLI::IsMember({"team", "device"}));
  CLI::Option* child_state =
      cmd->add_option("--child-state", o->child_state)->group("")->check(CLI::IsMember(workload_names()));
  cmd->add_flag("--child", o->child, "internal: one measurement in this process")
      ->group("")
      ->needs(child_n)
      ->needs(child_state);
  return {cmd, [o, &global, self] {
            if (!o->child) {  // a child measures what its parent checked
              const std::string problem = missing_peer_state(*o);
              if (!problem.empty()) throw BadInput(problem);
            }
            if (o->moduli) return with_kokkos(global, [&] { return moduli_bench(*o); });
            if (o->render) return render_bench(*o);
            if (o->child) return with_kokkos(global, [&] { return run_child(*o); });
            return run_children(*o, self);
          }};
}

}  // namespace cohdem::app
