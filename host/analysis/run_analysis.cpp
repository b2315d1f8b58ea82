#include "host/analysis/run_analysis.hpp"

#include <fmt/format.h>

#include "host/io/run_file.hpp"

namespace cohdem {

AnalysisSettings analysis_settings(const Scene& scene, double pressure) {
  AnalysisSettings s;
  s.zero_force = scene.zero_force(pressure);
  s.f0 = scene.material.f0;
  s.d_max = scene.grains.d_max;
  s.pressure_reduced = scene.reduced_pressure(pressure);
  s.histogram_bins = scene.analysis.histogram_bins;
  s.mesh.cells_per_a = scene.analysis.mesh_per_a;
  s.mesh.supersampling = scene.analysis.supersampling;
  s.mesh.a = scene.grains.d_max;
  return s;
}

RunAnalysis analyze_run(const std::string& path, bool write, const AnalysisOverrides& overrides,
                        const BootstrapOptions& bootstrap) {
  Scene scene = parse_scene(RunFile::scene_text(path), path + " (stored scene)");
  AnalysisSpec& spec = scene.analysis;
  spec.mesh_per_a = overrides.mesh_per_a.value_or(spec.mesh_per_a);
  spec.supersampling = overrides.supersampling.value_or(spec.supersampling);
  spec.histogram_bins = overrides.histogram_bins.value_or(spec.histogram_bins);
  RunAnalysis out;
  out.pressure_name = scene.pressure_name();
  const int n = RunFile::state_count(path);
  std::vector<double>& pressures = out.compression.pressure;
  std::vector<double>& phis = out.compression.phi;
  StateRecord previous;
  bool has_previous = false;
  for (int k = 0; k < n; ++k) {
    StateRecord r = RunFile::read_state(path, k);
    if (r.criteria.all() && is_sheared(r.state.cell)) {
      ++out.sheared_skipped;
    } else if (r.criteria.all()) {
      const StateAnalysis a =
          analyze_state(r.state, has_previous ? &previous.state : nullptr, analysis_settings(scene, r.state.pressure));
      // The compression branch with P > 0: the consolidation curve.
      if (r.branch == Branch::compression && a.pressure_reduced > 0 &&
          (pressures.empty() || a.pressure_reduced > pressures.back())) {
        pressures.push_back(a.pressure_reduced);
        phis.push_back(a.summary.phi);
      }
      out.states.emplace_back(k, a);
      out.labels.push_back(r.label);
    }
    previous = std::move(r);
    has_previous = true;
  }
  // MODEL.md section 7 defines the consolidation curve in x = P* = a P / F0, for cohesive
  // compressions only: a cohesionless run has no P*, and its pressure cycle no such regimes.
  if (scene.material.f0 > 0) {
    out.fit = fit_consolidation(pressures, phis, bootstrap);
  } else {
    out.no_fit_reason =
        "not made: the model defines it in P* = a P / F0, for cohesive compressions (this run has F0 = 0)";
    out.compression = {};
  }
  out.reduced_per_absolute = scene.reduced_pressure(1.0);
  if (scene.path.type == PathSpec::Type::probe) out.probes = probe_directions(RunFile::read_records(path), scene.path.ocr);
  if (write) write_run_analysis(path, out.states, out.fit.points > 0 ? &out.fit : nullptr, out.pressure_name);
  return out;
}

}  // namespace cohdem
