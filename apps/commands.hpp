#pragma once
// The subcommands of the cohdem program. Each command_*.cpp declares one subcommand and its
// options on the command line and returns what runs it; main.cpp builds the program's command
// line from them and runs the one given.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "ensemble.hpp"
#include "global_options.hpp"

namespace cohdem::app {

// A subcommand on the command line, and what runs it once the whole line is parsed and checked;
// `run` returns the exit status (exit_codes.hpp).
struct Subcommand {
  CLI::App* cli = nullptr;
  std::function<int()> run;
};

// `self` also runs the campaign's worker processes (campaign_workers.hpp).
Subcommand add_run_command(CLI::App& app, const GlobalOptions& global, const Ensemble& ensemble,
                           const std::string& self);
Subcommand add_info_command(CLI::App& app);
Subcommand add_repair_command(CLI::App& app);
Subcommand add_export_command(CLI::App& app);
Subcommand add_render_command(CLI::App& app);
Subcommand add_analyze_command(CLI::App& app);
Subcommand add_plot_command(CLI::App& app);
Subcommand add_moduli_command(CLI::App& app, const GlobalOptions& global);
// `self`: the path of this program, which runs each measurement in a child process.
Subcommand add_bench_command(CLI::App& app, const GlobalOptions& global, const std::string& self);

}  // namespace cohdem::app
