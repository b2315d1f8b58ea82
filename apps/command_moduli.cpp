// `cohdem moduli RUN.h5`: elastic moduli of the equilibrium states of a run file, written into
// it (each state's moduli group) and printed as a table.
#include <fmt/core.h>

#include <memory>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "exit_status.hpp"
#include "host/elastic/state_moduli.hpp"
#include "host/io/run_file.hpp"

namespace cohdem::app {
namespace {

struct ModuliOptionsCli {
  std::string file;
  int state = -1;  // every state when negative
  bool geometric = false;
  double pivot_tolerance = 1e-12;
  bool write = true;
};

void print_header() {
  fmt::print(
      "{:>5} {:<26} {:>9} {:>8} {:>6} {:>6} {:>7} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>9} {:>6} "
      "{:>8}\n",
      "state", "label", "P", "Phi", "z", "stable", "elastic", "B", "G", "C12", "B_voigt", "G_voigt", "B_reuss", "Z2",
      "f95", "bonds", "seconds");
}

void print_row(int k, const StateRecord& r, const ModuliResult& m) {
  const double seconds = m.assembly_seconds + m.factorization_seconds + m.solve_seconds;
  fmt::print(
      "{:>5} {:<26} {:>9.3g} {:>8.5f} {:>6.3f} {:>6} {:>7} {:>11.5g} {:>11.5g} {:>11.5g} {:>11.5g} {:>11.5g} "
      "{:>11.5g} {:>11.4g} {:>9.4f} {:>6} {:>8.3f}\n",
      k, r.label, r.state.pressure, r.summary.phi, r.summary.z, m.stable ? "yes" : "NO", m.elastic ? "yes" : "no",
      m.bulk, m.shear, m.c12, m.bulk_voigt, m.shear_voigt, m.bulk_reuss, m.z2, m.energy_fraction_95, m.bonds, seconds);
  if (!m.stable)
    fmt::print("      unstable: the factorization failed at column {} ({}); no moduli\n", m.failed_column,
               m.failed_dof);
  if (!m.elastic) {
    fmt::print("      not elastic: {} contact(s) at the sliding or rolling threshold:", m.threshold_pairs.size());
    for (std::size_t q = 0; q < m.threshold_pairs.size() && q < 10; ++q) fmt::print(" {}", m.threshold_pairs[q]);
    fmt::print("{}\n", m.threshold_pairs.size() > 10 ? " ..." : "");
  }
}

// Exit status 0, or kExitUnstableState when a state is unstable; throws BadInput for a state the
// file does not hold, and the errors of the run file (exit_status.hpp).
int moduli_command(const ModuliOptionsCli& o) {
  const Scene scene = parse_scene(RunFile::scene_text(o.file), o.file + " (stored scene)");
  const int n = RunFile::state_count(o.file);
  std::vector<int> states;
  if (o.state >= 0) {
    if (o.state >= n)
      throw BadInput(fmt::format("{}: --state {} out of range (valid: 0 to {})", o.file, o.state, n - 1));
    states.push_back(o.state);
  } else {
    for (int k = 0; k < n; ++k) states.push_back(k);
  }
  ModuliOptions options;
  options.geometric = o.geometric;
  options.pivot_tolerance = o.pivot_tolerance;
  fmt::print("{}: moduli of {} state(s){}{}\n", o.file, states.size(), o.geometric ? ", with geometric terms" : "",
             o.write ? "" : " (not written)");
  print_header();
  int unstable = 0;
  std::vector<std::pair<int, ModuliResult>> computed;
  for (int k : states) {
    const StateRecord r = RunFile::read_state(o.file, k);
    if (!r.criteria.all()) {
      fmt::print("{:>5} {:<26} skipped: not an equilibrium state\n", k, r.label);
      continue;
    }
    const ModuliResult m = state_moduli(scene, r.state, options);
    unstable += !m.stable;
    print_row(k, r, m);
    std::fflush(stdout);
    if (o.write) computed.emplace_back(k, m);
  }
  if (!computed.empty()) RunFile::write_moduli(o.file, computed);  // one rewrite for all
  return unstable > 0 ? kExitUnstableState : kExitSuccess;
}

}  // namespace

Subcommand add_moduli_command(CLI::App& app, const GlobalOptions& global) {
  auto o = std::make_shared<ModuliOptionsCli>();
  CLI::App* cmd = app.add_subcommand("moduli", "elastic moduli of the equilibrium states of a run file");
  cmd->add_option("file", o->file, "run file (HDF5); the results are written into it")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--state", o->state, "one state (index; default: every equilibrium state)")->check(whole_index());
  cmd->add_flag("--geometric", o->geometric, "include the geometric terms of the pre-existing forces");
  cmd->add_option("--pivot-tolerance", o->pivot_tolerance,
                  "a Cholesky pivot below this fraction of its diagonal entry means a zero mode")
      ->capture_default_str()
      ->check(finite_in(0.0, 1.0));
  cmd->add_flag("!--no-write", o->write, "print only, leave the file untouched");
  return {cmd, [o, &global] { return with_kokkos(global, [&] { return moduli_command(*o); }); }};
}

}  // namespace cohdem::app
