// `cohdem analyze RUN.h5 ...`: the measurements of MODEL.md section 7 on every equilibrium state,
// stored back into each run file, a table per run, the consolidation-curve fit per run and, for
// several runs, their joint fit beside the mean and sample-to-sample scatter of the runs' own.
#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "host/analysis/consolidation_fit.hpp"
#include "host/analysis/failure_points.hpp"
#include "host/analysis/run_analysis.hpp"
#include "host/state/statistics.hpp"

namespace cohdem::app {
namespace {

struct AnalyzeOptionsCli {
  std::vector<std::string> files;
  // Unset: each run's stored [analysis] settings.
  std::optional<double> mesh_per_a;
  std::optional<int> supersampling, bins;
  bool write = true;
  int bootstrap = BootstrapOptions{}.replicates;  // replicates behind the consolidation fits' errors
};

// "value +- error", or the value alone when there is no error (no bootstrap replicates).
std::string with_error(double value, double error, const char* format, const char* error_format = nullptr) {
  const std::string v = fmt::format(fmt::runtime(format), value);
  if (std::isnan(error)) return v;
  return v + " +- " + fmt::format(fmt::runtime(error_format ? error_format : format), error);
}

std::string errors_from(int replicates, const char* what) {
  return replicates > 0 ? fmt::format("errors from {} bootstrap replicates{}", replicates, what)
                        : std::string("no errors (no bootstrap replicates)");
}

void print_run(const std::string& path, const RunAnalysis& a) {
  fmt::print("{}: {} equilibrium states{}\n", path, a.states.size(),
             a.sheared_skipped > 0 ? fmt::format(" ({} more of a sheared cell not analysed: the density field of a "
                                                 "sheared cell is not measured yet)",
                                                 a.sheared_skipped)
                                   : "");
  fmt::print(
      "{:>5} {:<26} {:>9} {:>7} {:>6} {:>6} {:>6} {:>6} {:>5} {:>6} {:>6} {:>6} {:>9} {:>9} {:>15} {:>7} {:>13} "
      "{:>11} {:>7} {:>6} {:>6} {:>6} {:>6}\n",
      "state", "label", a.pressure_name, "Phi", "z", "z+", "z-", "z0", "dist", "x22", "x0", "z*", "<F_N>", "7piaP/9zF",
      "kept/lost/new", "Phi_m", "d_F", "xi", "xi'", "q/p", "a_c", "a_n", "a_t");
  for (std::size_t q = 0; q < a.states.size(); ++q) {
    const auto& [k, s] = a.states[q];
    const auto& f = s.density.fit;
    fmt::print(
        "{:>5} {:<26} {:>9.4g} {:>7.4f} {:>6.3f} {:>6.3f} {:>6.3f} {:>6.3f} {:>5} {:>6.3f} {:>6.3f} {:>6.3f} "
        "{:>9.4g} {:>9.4g} {:>15} {:>7.4f} {:>13} {:>11} {:>7.3g} {:>6.3f} {:>6.3f} {:>6.3f} {:>6.3f}\n",
        k, a.labels[q], s.pressure_reduced, s.summary.phi, s.summary.z, s.summary.z_plus, s.summary.z_minus,
        s.summary.z_zero, s.summary.distant, s.x22, s.x0, s.z_star, s.mean_fn, s.mean_fn_predicted,
        s.changes.maintained < 0
            ? std::string("-")
            : fmt::format("{}/{}/{}", s.changes.maintained, s.changes.destroyed, s.changes.created),
        s.density.phi_mesh, std::isnan(f.d_f) ? std::string("-") : fmt::format("{:.3f}+-{:.3f}", f.d_f, f.d_f_error),
        std::isnan(f.xi) ? std::string("-") : fmt::format("{:.3g}+-{:.2g}", f.xi, f.xi_error), s.density.pores.xi_prime,
        s.q_over_p, s.fabric.a_c, s.fabric.a_n, s.fabric.a_t);
  }
  const ConsolidationFit& c = a.fit;
  const std::string p = a.pressure_name.substr(0, 1);
  if (!a.no_fit_reason.empty()) {
    fmt::print("consolidation fit: {}\n", a.no_fit_reason);
  } else if (c.points == 0) {
    fmt::print("consolidation fit: too few compression states (it needs at least {})\n", kConsolidationMinimumPoints);
  } else {
    fmt::print(
        "consolidation fit ({} states from {}0 = {}, Phi0 = {}{}): lambda = {}, Phi_M = {}, alpha = {}, "
        "{}1 = {:.4g}, slope below {}0 = {:.4f}, rms(1/Phi) = {:.2g}; {}\n",
        c.points, p, with_error(c.p0, c.p0_error, "{:.4g}", "{:.2g}"), with_error(c.phi0, c.phi0_error, "{:.4f}"),
        c.converged ? "" : ", NOT converged", with_error(c.lambda, c.lambda_error, "{:.5f}"),
        with_error(c.phi_m, c.phi_m_error, "{:.5f}"), with_error(c.alpha, c.alpha_error, "{:.4f}"), p, c.p1, p,
        c.regime_i_slope, c.rms, errors_from(c.replicates, ""));
  }
}

void print_joint_fit(const std::vector<RunAnalysis>& runs, int replicates) {
  std::vector<CompressionCurve> curves;
  for (const RunAnalysis& r : runs) curves.push_back(r.compression);
  const JointConsolidationFit j = fit_consolidation_jointly(curves, {replicates});
  if (j.runs < 2) return;
  const std::string p = runs.front().pressure_name.substr(0, 1);
  fmt::print(
      "  joint fit of {} runs ({}0 shared, each run its own Phi0{}): lambda = {}, Phi_M = {}, alpha = {}, "
      "{}0 = {}, rms(1/Phi) = {:.2g}; {}\n",
      j.runs, p, j.converged ? "" : ", NOT converged", with_error(j.lambda, j.lambda_error, "{:.5f}"),
      with_error(j.phi_m, j.phi_m_error, "{:.5f}"), with_error(j.alpha, j.alpha_error, "{:.4f}"), p,
      with_error(j.p0, j.p0_error, "{:.4g}", "{:.2g}"), j.rms, errors_from(j.replicates, " of the runs"));
}

// One fitted parameter of every fitted run.
std::vector<double> fitted(const std::vector<RunAnalysis>& runs, double ConsolidationFit::*member) {
  std::vector<double> v;
  for (const RunAnalysis& r : runs)
    if (r.fit.points > 0) v.push_back(r.fit.*member);
  return v;
}

// A yield-surface probe's failure points over the runs, per consolidation pressure, and the
// modified Cam-clay ellipse fitted to each level and to all levels together.
void print_failure_points(const std::vector<RunAnalysis>& runs) {
  std::vector<ProbeDirection> all;
  for (const RunAnalysis& r : runs) all.insert(all.end(), r.probes.begin(), r.probes.end());
  if (all.empty()) return;
  const std::vector<FailurePoint> points = failure_points(all);
  const double reduced = runs.front().reduced_per_absolute;
  const std::string p = runs.front().pressure_name;
  fmt::print("yield probe: failure points over {} run(s), (p, q) / p_c (p_c the consolidation {}), mean +- standard "
             "error over the samples that failed; bracket: half the last step\n",
             runs.size(), p);
  fmt::print("{:>10} {:>7} {:>7} {:>18} {:>18} {:>8}\n", "p_c", "theta", "failed", "p/p_c", "q/p_c", "bracket");
  for (const FailurePoint& f : points)
    fmt::print("{:>10.4g} {:>7g} {:>7} {:>18} {:>18} {:>8.3g}\n", f.consolidation * reduced, f.theta,
               fmt::format("{}/{}", f.failed, f.samples),
               f.failed ? fmt::format("{:.4f} +- {:.4f}", f.p, f.p_error) : std::string("-"),
               f.failed ? fmt::format("{:.4f} +- {:.4f}", f.q, f.q_error) : std::string("-"), f.bracket);
  const auto print_fit = [&](const std::string& what, const std::vector<FailurePoint>& level) {
    const CamClayFit c = fit_cam_clay(level);
    if (c.points == 0) {
      fmt::print("  modified Cam-clay, {}: no fit (fewer than 2 failure points, or one that no surface reaches)\n", what);
      return;
    }
    fmt::print("  modified Cam-clay (ellipse q'^2 = M^2 (p' + t)(1 - p'), critical-state line q' = M (p' + t)), {}: "
               "M = {:.4f}, t = {:.4f}, critical state at (p', q') = ({:.4f}, {:.4f}), rms of the radial misses {:.3g} "
               "over {} points\n",
               what, c.m, c.t, c.peak_p(), c.peak_q(), c.rms, c.points);
  };
  std::vector<double> levels;
  for (const FailurePoint& f : points)
    if (levels.empty() || levels.back() != f.consolidation) levels.push_back(f.consolidation);
  // Each sample's own fit at a level: the sample-to-sample scatter of M and t.
  const auto per_sample = [&](double level) {
    std::vector<double> m, t;
    for (const RunAnalysis& r : runs) {
      std::vector<FailurePoint> own;
      for (const FailurePoint& f : failure_points(r.probes))
        if (f.consolidation == level) own.push_back(f);
      const CamClayFit c = fit_cam_clay(own);
      if (c.points > 0) m.push_back(c.m), t.push_back(c.t);
    }
    if (m.size() < 2) return;
    const auto [mm, sm] = mean_and_deviation(m);
    const auto [tm, st] = mean_and_deviation(t);
    fmt::print("    the {} samples' own fits: M = {:.4f} +- {:.4f}, t = {:.4f} +- {:.4f} (mean +- standard deviation)\n",
               m.size(), mm, sm, tm, st);
  };
  for (double level : levels) {
    std::vector<FailurePoint> at;
    for (const FailurePoint& f : points)
      if (f.consolidation == level) at.push_back(f);
    print_fit(fmt::format("p_c = {:.4g}", level * reduced), at);
    per_sample(level);
  }
  if (levels.size() > 1) print_fit("every level together", points);
}

int analyze_command(const AnalyzeOptionsCli& o) {
  std::vector<RunAnalysis> runs;
  for (const std::string& file : o.files) {
    runs.push_back(analyze_run(file, o.write, {o.mesh_per_a, o.supersampling, o.bins}, {o.bootstrap}));
    print_run(file, runs.back());
  }
  const std::size_t fits = fitted(runs, &ConsolidationFit::lambda).size();
  if (fits > 1) {
    const auto [l, dl] = mean_and_deviation(fitted(runs, &ConsolidationFit::lambda));
    const auto [m, dm] = mean_and_deviation(fitted(runs, &ConsolidationFit::phi_m));
    const auto [al, dal] = mean_and_deviation(fitted(runs, &ConsolidationFit::alpha));
    const auto [p0, dp0] = mean_and_deviation(fitted(runs, &ConsolidationFit::p0));
    const std::string p = runs.front().pressure_name.substr(0, 1);
    fmt::print("campaign of {} fitted runs:\n", fits);
    print_joint_fit(runs, o.bootstrap);
    fmt::print(
        "  the runs' own fits: lambda = {:.5f} +- {:.5f}, Phi_M = {:.5f} +- {:.5f}, alpha = {:.4f} +- {:.4f}, "
        "{}0 = {:.4g} +- {:.2g} (mean +- sample-to-sample standard deviation)\n",
        l, dl, m, dm, al, dal, p, p0, dp0);
  } else if (runs.size() > 1) {
    fmt::print("campaign of {} runs: {} fitted, too few for a sample-to-sample scatter\n", runs.size(), fits);
  }
  print_failure_points(runs);
  return kExitSuccess;
}

}  // namespace

Subcommand add_analyze_command(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptionsCli>();
  CLI::App* cmd =
      app.add_subcommand("analyze", "measurements of docs/MODEL.md section 7 on the equilibrium states of run files");
  cmd->add_option("files", o->files, "run files (HDF5); several: also their joint fit and the sample-to-sample scatter")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--mesh-per-a", o->mesh_per_a,
                  "indicator mesh cells per diameter a (default: the run's [analysis] mesh_per_a)")
      ->check(finite_positive());
  cmd->add_option("--supersampling", o->supersampling,
                  "s x s points per mesh cell (default: the run's [analysis] supersampling)")
      ->check(whole_in(1, 64));
  cmd->add_option("--bins", o->bins, "bins of the force distributions (default: the run's [analysis] histogram_bins)")
      ->check(whole_in(1, 100000));
  cmd->add_option("--bootstrap", o->bootstrap, "bootstrap replicates behind the consolidation fits' errors (0: none)")
      ->capture_default_str()
      ->check(whole_in(0, 100000));
  cmd->add_flag("!--no-write", o->write, "print only, leave the files untouched");
  return {cmd, [o] { return analyze_command(*o); }};
}

}  // namespace cohdem::app
