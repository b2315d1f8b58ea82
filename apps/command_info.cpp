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

// One line of the table; a damaged state gets its problem instead, and the others are still listed.
void print_state(const std::string& path, int k, int& damaged) {
  StateRecord r;
  try {
    r = RunFile::read_state(path, k);
  } catch (const std::exception& e) {
    ++damaged;
    fmt::print("{:>5} DAMAGED: {}\n", k, e.what());
    return;
  }
  const SystemState& s = r.state;
  const StateSummary& m = r.summary;
  fmt::print(
      "{:>5} {:<26} {:>12.6g} {:>10} {:>6} {:>9.5f} {:>11.5g} {:>11.5g} {:>11.5g} {:>7.4f} {:>6.3f} {:>6.3f} "
      "{:>6.3f} {:>10.4g} {:>6}  {:<16} {:>8} {:>8}\n",
      k, r.label, s.time, s.step, s.particles.size(), m.phi, s.pressure, s.stress[0][0], s.stress[1][1], m.z, m.z_plus,
      m.z_minus, m.z_zero, r.stage_time, r.equilibrated ? "yes" : "no",
      fmt::format("{} {} {} {}", int(r.criteria.force), int(r.criteria.moment), int(r.criteria.stress),
                  int(r.criteria.kinetic)),
      measure(r.measures.max_dashpot_force), measure(r.measures.max_dashpot_moment));
}

// Exit 2 when any state or the time series is damaged (each is reported on its line); a file that
// is no run file this build reads throws DamagedRunFile (exit_status.hpp).
int info_command(const std::string& path) {
  const int n = RunFile::state_count(path);
  std::string rows;
  bool series_damaged = false;
  try {
    rows = fmt::format("{} time-series rows", RunFile::read_timeseries(path).size());
  } catch (const std::exception& e) {
    series_damaged = true;
    rows = fmt::format("time series DAMAGED: {}", e.what());
  }
  fmt::print("{}: {} states, {}\n", path, n, rows);
  const int format = RunFile::format_version_of(path);
  if (format >= 5)
    fmt::print("format {}: every file sealed (length and SHA-256); each state checked against the run's identity, "
               "its index and its checksum\n", format);
  else
    fmt::print("format {}: written before checksums (format 5): its files carry none, so only their values are "
               "checked; damage that leaves the values plausible goes unseen\n", format);
  fmt::print(
      "{:>5} {:<26} {:>12} {:>10} {:>6} {:>9} {:>11} {:>11} {:>11} {:>7} {:>6} {:>6} {:>6} {:>10} {:>6}  {:<16} "
      "{:>8} {:>8}\n",
      "state", "label", "time", "step", "N", "Phi", "P", "sigma_1", "sigma_2", "z", "z+", "z-", "z0", "stage_time",
      "goal", "criteria F M S K", "dash_F", "dash_M");
  int damaged = 0;
  for (int k = 0; k < n; ++k) print_state(path, k, damaged);
  if (damaged > 0 || series_damaged) {
    fmt::print(stderr, "cohdem: {}: damaged: {} of {} states{}\n", path, damaged, n,
               series_damaged ? ", and the time series" : "");
    return kExitBadInput;
  }
  return kExitSuccess;
}

}  // namespace

Subcommand add_info_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("info", "summarize a run file: states, cell, pressure, criteria");
  cmd->add_option("file", *path, "run file (HDF5)")->required()->check(CLI::ExistingFile);
  return {cmd, [path] { return info_command(*path); }};
}

}  // namespace cohdem::app
