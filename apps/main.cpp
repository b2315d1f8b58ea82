// The cohdem command-line program: the subcommands of commands.hpp on one command line, the one
// given run once the whole line is parsed and checked.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "exit_status.hpp"
#include "global_options.hpp"
#include "program_files.hpp"

namespace {

// CLI11's message (it names the option and the reason), under the program's name.
std::string failure_message(const CLI::App* app, const CLI::Error& e) {
  return fmt::format("cohdem: {}\nRun with {} for more information.\n", e.what(), app->get_help_ptr()->get_name());
}

// The subcommand's exit status: what it returns, or what it threw, mapped and reported once
// under its name (exit_status.hpp) rather than by an abort.
int run_reporting(const cohdem::app::Subcommand& s) {
  try {
    return s.run();
  } catch (const std::exception& e) {
    return cohdem::app::report_error(e, s.cli->get_name() + ": ");
  }
}

int dispatch(int argc, char** argv, const cohdem::app::Ensemble& ensemble) {
  using namespace cohdem::app;
  CLI::App app{"cohdem: discrete-element simulation of cohesive powders in 2D"};
  // At most one subcommand; none is refused below, after CLI11 has named any word it does not know.
  app.require_subcommand(0, 1);
  app.failure_message(failure_message);
  GlobalOptions global;
  add_global_options(app, global);
  const std::vector<Subcommand> subcommands = {
    // The worker processes are this program, wherever they change directory and however it was called.
    add_run_command(app, global, ensemble, this_program(argv[0])),
    add_info_command(app),
    add_repair_command(app),
    add_export_command(app),
    add_render_command(app),
    add_analyze_command(app),
    add_plot_command(app),
    add_moduli_command(app, global),
    add_bench_command(app, global, argv[0]),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (or the help); a bad command line is bad input like any other.
    return app.exit(e) == kExitSuccess ? kExitSuccess : kExitBadInput;
  }
  for (const Subcommand& s : subcommands)
    if (s.cli->parsed()) return run_reporting(s);
  std::string names;
  for (const Subcommand& s : subcommands) names += (names.empty() ? "" : ", ") + s.cli->get_name();
  fmt::print(stderr, "cohdem: a subcommand is required: {}\nRun with --help for more information.\n", names);
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  // MPI first (before any thread starts), and only under mpirun (ensemble.hpp).
  const cohdem::app::Ensemble ensemble = cohdem::app::start_ensemble(&argc, &argv);
  const int status = dispatch(argc, argv, ensemble);
  cohdem::app::finish_ensemble(ensemble);
  return status;
}
