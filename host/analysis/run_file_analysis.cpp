#include "host/analysis/analysis_file.hpp"
#include "host/io/run_file_hdf5.hpp"

namespace cohdem {

using namespace run_file_detail;

namespace {

void replace_group(const Io& io, hid_t parent, const char* name) {
  if (H5Lexists(parent, name, H5P_DEFAULT) > 0)
    io.check(H5Ldelete(parent, name, H5P_DEFAULT), std::string("replacing ") + name);
}

void write_state_analysis(const Io& io, hid_t state, const StateAnalysis& a, const std::string& pressure_name) {
  replace_group(io, state, "analysis");
  Handle g = create_group(io, state, "analysis");
  const std::pair<const char*, double> scalars[] = {{"pressure_reduced", a.pressure_reduced},
                                                    {"phi", a.summary.phi},
                                                    {"z", a.summary.z},
                                                    {"z_plus", a.summary.z_plus},
                                                    {"z_minus", a.summary.z_minus},
                                                    {"z_zero", a.summary.z_zero},
                                                    {"x22", a.x22},
                                                    {"x0", a.x0},
                                                    {"z_star", a.z_star},
                                                    {"mean_fn", a.mean_fn},
                                                    {"mean_fn_predicted", a.mean_fn_predicted},
                                                    {"phi_mesh", a.density.phi_mesh},
                                                    {"d_F", a.density.fit.d_f},
                                                    {"d_F_error", a.density.fit.d_f_error},
                                                    {"xi", a.density.fit.xi},
                                                    {"xi_error", a.density.fit.xi_error},
                                                    {"xi_pores", a.density.pores.xi_prime},
                                                    {"I_fit_prefactor", a.density.fit.prefactor},
                                                    {"q_over_p", a.q_over_p},
                                                    {"a_c", a.fabric.a_c},
                                                    {"a_n", a.fabric.a_n},
                                                    {"a_t", a.fabric.a_t},
                                                    {"theta_c", a.fabric.theta_c},
                                                    {"theta_n", a.fabric.theta_n},
                                                    {"theta_t", a.fabric.theta_t}};
  for (const auto& [name, value] : scalars) write_attr(io, g, name, &value);
  const std::pair<const char*, int> counts[] = {
      {"distant", a.summary.distant},       {"rattlers", a.rattlers},
      {"maintained", a.changes.maintained}, {"destroyed", a.changes.destroyed},
      {"created", a.changes.created},       {"mesh", a.density.nx},
      {"pores", a.density.pores.count},     {"percolating_pores", a.density.pores.percolating}};
  for (const auto& [name, value] : counts) write_attr(io, g, name, &value);
  write_attr(io, g, "pressure_name", pressure_name);
  const double range[2] = {a.density.fit.k_lo, a.density.fit.k_hi};
  write_attr(io, g, "k_fit_range", range, {2});
  const double fabric[3] = {a.fabric.f11, a.fabric.f22, a.fabric.f12};
  write_attr(io, g, "fabric", fabric, {3});
  write_array(io, g, "fn_edges", a.fn.edges);
  write_array(io, g, "fn_counts", a.fn.density);
  write_array(io, g, "fn_over_p_edges", a.fn_over_p.edges);
  write_array(io, g, "fn_over_p_counts", a.fn_over_p.density);
  write_array(io, g, "k", a.density.scattering.k);
  write_array(io, g, "I", a.density.scattering.intensity);
}

void write_fit(const Io& io, hid_t file, const ConsolidationFit& f) {
  replace_group(io, file, "analysis");
  Handle g = create_group(io, file, "analysis");
  const std::pair<const char*, double> scalars[] = {{"lambda", f.lambda},
                                                    {"lambda_error", f.lambda_error},
                                                    {"phi_M", f.phi_m},
                                                    {"phi_M_error", f.phi_m_error},
                                                    {"alpha", f.alpha},
                                                    {"alpha_error", f.alpha_error},
                                                    {"P0", f.p0},
                                                    {"phi0", f.phi0},
                                                    {"P1", f.p1},
                                                    {"rms", f.rms},
                                                    {"P0_error", f.p0_error},
                                                    {"phi0_error", f.phi0_error},
                                                    {"regime_I_slope", f.regime_i_slope}};
  for (const auto& [name, value] : scalars) write_attr(io, g, name, &value);
  const int converged = f.converged;
  write_attr(io, g, "points", &f.points);
  write_attr(io, g, "converged", &converged);
  write_attr(io, g, "bootstrap_replicates", &f.replicates);
}

}  // namespace

void write_run_analysis(const std::string& path, const std::vector<std::pair<int, StateAnalysis>>& states,
                        const ConsolidationFit* fit, const std::string& pressure_name) {
  std::vector<int> indices;
  for (const auto& entry : states) indices.push_back(entry.first);
  std::size_t next = 0;  // states are edited in the order given
  edit_run(
      path, "writing the analysis", indices,
      [&](const Io& io, hid_t state, int) { write_state_analysis(io, state, states[next++].second, pressure_name); },
      fit ? RootEdit([&](const Io& io, hid_t file) { write_fit(io, file, *fit); }) : RootEdit());
}

}  // namespace cohdem
