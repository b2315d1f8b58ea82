// `cohdem plot RUN.h5 ... -o DIR`: the plots of analysed run files, drawn by scripts/plot_run.py
// (installed beside the program, plot_runs.hpp).
#include <memory>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "plot_runs.hpp"

namespace cohdem::app {
namespace {

struct PlotOptions {
  std::vector<std::string> files;
  std::string directory;
};

}  // namespace

Subcommand add_plot_command(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd =
      app.add_subcommand("plot", "plots (PNG) of analysed run files: Phi(P*), the fit, z, P(F_N), I(k), moduli");
  cmd->add_option("files", o->files, "run files analysed by cohdem analyze")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->directory, "folder of the PNG files (made when missing)")
      ->required()
      ->check(folder_to_write());
  // The script's own exit status: 2 for a file it cannot plot, like the other subcommands.
  return {cmd, [o] { return plot_runs(o->files, o->directory); }};
}

}  // namespace cohdem::app
