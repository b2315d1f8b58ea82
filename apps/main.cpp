// The cohdem command-line program.
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "bench/workloads.hpp"
#include "commands.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace {

// Kokkos comes up after the command line is parsed, with the requested thread count.
int with_kokkos(int threads, const std::function<int()>& body) {
#if defined(_OPENMP)
  if (threads > 0) omp_set_num_threads(threads);
#else
  (void)threads;
#endif
  Kokkos::ScopeGuard guard;
  return body();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cohdem::app;
  CLI::App app{"cohdem: discrete-element simulation of cohesive powders in 2D"};
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads, "number of CPU threads (default: OMP_NUM_THREADS or all cores)");
  int status = 0;

#if defined(COHDEM_WITH_HOST)
  RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "run a scene: prepare the sample, apply the loading program");
  run_cmd->add_option("scene", run.scene_path, "scene file (TOML)")->required();
  run_cmd->add_option("-o,--output", run.output, "folder of the run files (default: the scene's [output] directory)");
  run_cmd->add_flag("--check", run.check_only, "validate the scene and print the plan, write nothing");
  run_cmd->callback([&] { status = with_kokkos(threads, [&] { return run_command(run); }); });

  std::string info_path;
  auto* info_cmd = app.add_subcommand("info", "summarize a run file: states, cell, pressure, criteria");
  info_cmd->add_option("file", info_path, "run file (HDF5)")->required();
  info_cmd->callback([&] { status = info_command(info_path); });

  RenderOptionsCli render;
  auto* render_cmd = app.add_subcommand("render", "draw saved states offscreen as PNG (docs/MODEL.md section 8)");
  render_cmd->add_option("file", render.file, "run file (HDF5)")->required();
  render_cmd->add_option("-o,--output", render.output, "PNG file (with --all: OUT_NNNNN.png)")->required();
  render_cmd->add_option("--state", render.state, "state index (default: the last)")->check(CLI::NonNegativeNumber);
  render_cmd->add_flag("--all", render.all, "every state, as a numbered sequence");
  render_cmd->add_option("--kind", render.kind, "network (forces), displacements (to the next state), increments "
                         "(elastic response, needs cohdem moduli)")
      ->check(CLI::IsMember({"network", "displacements", "increments"}));
  render_cmd->add_option("--width", render.width, "image width in pixels (the height follows the cell)")
      ->check(CLI::Range(1, 16384));
  render_cmd->add_option("--force-scale", render.force_scale,
                         "|F_N| drawn at the widest segment, fixed across a sequence (default: the largest)")
      ->check(CLI::PositiveNumber);
  render_cmd->add_option("--max-width", render.max_width, "widest segment in pixels (default: 0.4 mean diameters)")
      ->check(CLI::PositiveNumber);
  render_cmd->add_option("--magnification", render.magnification, "displacement arrows (default: longest = 2 diameters)")
      ->check(CLI::PositiveNumber);
  render_cmd->add_flag("--fill", render.fill, "disks lightly filled instead of outlined");
  render_cmd->add_flag("--distant-blue", render.distant_blue, "distant attractive pairs in blue");
  render_cmd->add_option("--samples", render.samples, "multisampling (antialiasing) samples")->check(CLI::Range(1, 32));
  render_cmd->callback([&] { status = render_command(render); });

  AnalyzeOptionsCli analyze;
  auto* analyze_cmd = app.add_subcommand("analyze", "measurements of docs/MODEL.md section 7 on the equilibrium states of run files");
  analyze_cmd->add_option("files", analyze.files, "run files (HDF5); several: also their joint fit and the sample-to-sample scatter")
      ->required();
  analyze_cmd->add_option("--mesh-per-a", analyze.mesh_per_a,
                          "indicator mesh cells per diameter a (default: the run's [analysis] mesh_per_a)")
      ->check(CLI::PositiveNumber);
  analyze_cmd->add_option("--supersampling", analyze.supersampling,
                          "s x s points per mesh cell (default: the run's [analysis] supersampling)")
      ->check(CLI::Range(1, 64));
  analyze_cmd->add_option("--bins", analyze.bins,
                          "bins of the force distributions (default: the run's [analysis] histogram_bins)")
      ->check(CLI::Range(1, 100000));
  analyze_cmd->add_option("--bootstrap", analyze.bootstrap,
                          "bootstrap replicates behind the consolidation fits' errors (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  analyze_cmd->add_flag("!--no-write", analyze.write, "print only, leave the files untouched");
  analyze_cmd->callback([&] { status = analyze_command(analyze); });

  std::vector<std::string> plot_files;
  std::string plot_dir;
  auto* plot_cmd = app.add_subcommand("plot", "plots (PNG) of analysed run files: Phi(P*), the fit, z, P(F_N), I(k), moduli");
  plot_cmd->add_option("files", plot_files, "run files analysed by cohdem analyze")->required();
  plot_cmd->add_option("-o,--output", plot_dir, "folder of the PNG files")->required();
  plot_cmd->callback([&] { status = plot_command(plot_files, plot_dir); });

  ModuliOptionsCli moduli;
  auto* moduli_cmd = app.add_subcommand("moduli", "elastic moduli of the equilibrium states of a run file");
  moduli_cmd->add_option("file", moduli.file, "run file (HDF5); the results are written into it")->required();
  moduli_cmd->add_option("--state", moduli.state, "one state (index; default: every equilibrium state)")
      ->check(CLI::NonNegativeNumber);
  moduli_cmd->add_flag("--geometric", moduli.geometric, "include the geometric terms of the pre-existing forces");
  moduli_cmd->add_option("--pivot-tolerance", moduli.pivot_tolerance,
                         "a Cholesky pivot below this fraction of its diagonal entry means a zero mode")
      ->check(CLI::Range(0.0, 1.0));
  moduli_cmd->add_flag("!--no-write", moduli.write, "print only, leave the file untouched");
  moduli_cmd->callback([&] { status = with_kokkos(threads, [&] { return moduli_command(moduli); }); });
#endif

  BenchOptions bench;
  auto* bench_cmd = app.add_subcommand("bench", "throughput of the step kernels (particle-steps per second)");
  bench.data_dir = default_data_dir();
  bench_cmd->add_option("--data", bench.data_dir, "folder of the LAMMPS peer states (stateA_N.data, stateB_N.data)")
      ->capture_default_str();
  bench_cmd->add_option("--sizes", bench.sizes, "comma-separated N");
  bench_cmd->add_option("--states", bench.states, "comma-separated workloads: A, A-cohesive, B-cohesive");
  bench_cmd->add_option("--thread-counts", bench.threads, "comma-separated thread counts");
  bench_cmd->add_option("--steps", bench.steps, "timed steps per measurement")->check(CLI::PositiveNumber);
  bench_cmd->add_option("--repeats", bench.repeats,
                        "timed blocks of --steps per measurement; the fastest and the median are reported "
                        "(a shared machine's noise)")
      ->check(CLI::Range(1, 100));
  bench_cmd->add_flag("--scalar-pairs", bench.scalar_pairs,
                      "the scalar pair loop even where the build has the AVX-512 one (to compare them)");
  bench_cmd->add_option("--local-damping", bench.local_damping,
                        "local damping lambda of the kicks, as in the relaxations of the shipped scenes (0.3)")
      ->check(CLI::Range(0.0, 0.99));
#if defined(COHDEM_WITH_HOST)
  bench_cmd->add_flag("--moduli", bench.moduli, "time the elastic moduli (stiffness matrix, CHOLMOD) instead");
  bench_cmd->add_option("--moduli-sizes", bench.moduli_sizes, "comma-separated N of the moduli benchmark "
                        "(peer states; 98784 and 113400: the 10976 one tiled 3 x 3, the 1400 one 9 x 9)");
  bench_cmd->add_flag("--render", bench.render, "time the force-network pictures instead");
  bench_cmd->add_option("--render-sizes", bench.render_sizes, "comma-separated N of the rendering benchmark");
  bench_cmd->add_option("--render-width", bench.render_width, "picture width in pixels")->check(CLI::Range(16, 16384));
#endif
  bench_cmd->add_flag("--child", bench.child, "internal: one measurement in this process")->group("");
  bench_cmd->add_option("--child-n", bench.child_n)->group("");
  bench_cmd->add_option("--child-state", bench.child_state)->group("");
  bench_cmd->callback([&] {
#if defined(COHDEM_WITH_HOST)
    if (bench.moduli) {
      status = with_kokkos(threads, [&] { return moduli_bench(bench); });
      return;
    }
    if (bench.render) {
      status = render_bench(bench);
      return;
    }
#endif
    if (bench.child) {
      status = with_kokkos(threads, [&] { return bench_command(bench, argv[0]); });
    } else {
      status = bench_command(bench, argv[0]);
    }
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (or the help); a bad command line exits 2, like any bad input.
    return app.exit(e) == 0 ? 0 : 2;
  }
  return status;
}
