// `cohdem info RUN.h5`: what a run file holds, one line per state, with the largest net dashpot
// force and moment on a disk (dash_F, dash_M): what the static criteria leave out.
#include <fmt/core.h>

#include <cmath>
#include <exception>
#include <memory>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "host/io/run_file.hpp"

namespace cohdem::app {
namespace {

// A measure of the equilibrium criterion, "-" for states that are not relaxations.
std::string measure(double v) { return std::isnan(v) ? "-" : fmt::format("{:.2g}", v); }

int info_command(const std::string& path) {
  try {
    const int n = RunFile::state_count(path);
    const auto rows = RunFile::read_timeseries(path);
    fmt::print("{}: {} states, {} time-series rows\n", path, n, rows.size());
    fmt::print(
        "{:>5} {:<26} {:>12} {:>10} {:>6} {:>9} {:>11} {:>11} {:>11} {:>7} {:>6} {:>6} {:>6} {:>10} {:>6}  {:<16} "
        "{:>8} {:>8}\n",
        "state", "label", "time", "step", "N", "Phi", "P", "sigma_1", "sigma_2", "z", "z+", "z-", "z0", "stage_time",
        "goal", "criteria F M S K", "dash_F", "dash_M");
    for (int k = 0; k < n; ++k) {
      const StateRecord r = RunFile::read_state(path, k);
      const SystemState& s = r.state;
      const StateSummary& m = r.summary;
      fmt::print(
          "{:>5} {:<26} {:>12.6g} {:>10} {:>6} {:>9.5f} {:>11.5g} {:>11.5g} {:>11.5g} {:>7.4f} {:>6.3f} {:>6.3f} "
          "{:>6.3f} {:>10.4g} {:>6}  {:<16} {:>8} {:>8}\n",
          k, r.label, s.time, s.step, s.particles.size(), m.phi, s.pressure, s.stress[0][0], s.stress[1][1], m.z,
          m.z_plus, m.z_minus, m.z_zero, r.stage_time, r.equilibrated ? "yes" : "no",
          fmt::format("{} {} {} {}", int(r.criteria.force), int(r.criteria.moment), int(r.criteria.stress),
                      int(r.criteria.kinetic)),
          measure(r.measures.max_dashpot_force), measure(r.measures.max_dashpot_moment));
    }
    return kExitSuccess;
  } catch (const std::exception& e) {  // not a run file, or not one this version reads
    fmt::print(stderr, "cohdem: {}\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace

Subcommand add_info_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("info", "summarize a run file: states, cell, pressure, criteria");
  cmd->add_option("file", *path, "run file (HDF5)")->required()->check(CLI::ExistingFile);
  return {cmd, [path] { return info_command(*path); }};
}

}  // namespace cohdem::app
