#include "host/campaign.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <tuple>

#include "host/run_file.hpp"
#include "host/run_file_hdf5.hpp"
#include "host/statistics.hpp"

namespace cohdem {
namespace {

namespace fs = std::filesystem;
using namespace run_file_detail;

void write_h5(const std::string& path, const std::vector<CampaignRow>& rows) {
  init_hdf5();
  const Io io{path};
  Handle file = io.check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                         "creating the file");
  write_attr(io, file, "format", std::string("cohdem-campaign"));
  std::vector<std::string> types;
  for (const CampaignRow& r : rows)
    if (types.empty() || types.back() != r.type) types.push_back(r.type);
  for (const std::string& t : types) {
    Handle g = create_group(io, file, t);
    std::vector<int> state, samples, equilibrated;
    std::vector<double> p, pm, ps, zm, zs;
    std::string branches;
    for (const CampaignRow& r : rows) {
      if (r.type != t) continue;
      state.push_back(r.state);
      samples.push_back(r.samples);
      equilibrated.push_back(r.equilibrated);
      p.push_back(r.pressure);
      pm.push_back(r.phi_mean);
      ps.push_back(r.phi_std);
      zm.push_back(r.z_mean);
      zs.push_back(r.z_std);
      branches += (branches.empty() ? "" : ",") + r.branch;
    }
    write_array(io, g, "state", state);
    write_array(io, g, "pressure", p);
    write_array(io, g, "samples", samples);
    write_array(io, g, "equilibrated", equilibrated);
    write_array(io, g, "phi_mean", pm);
    write_array(io, g, "phi_std", ps);
    write_array(io, g, "z_mean", zm);
    write_array(io, g, "z_std", zs);
    write_attr(io, g, "branch", branches);  // one comma-separated name per row
  }
  io.check(file.close(), "closing");
}

}  // namespace

std::vector<SampleId> campaign_samples(const Scene& scene) {
  std::vector<SampleId> out;
  for (SampleType t : scene.sample.types)
    for (int k = 0; k < scene.sample.samples; ++k) out.push_back({t, scene.sample.seed + std::uint64_t(k)});
  return out;
}

std::vector<CampaignRow> campaign_rows(const Scene& scene) {
  std::vector<CampaignRow> rows;
  for (SampleType t : scene.sample.types) {
    const std::vector<Stage> plan = sample_plan(scene, t);
    std::vector<std::vector<StateRecord>> per_sample;
    for (const SampleId& id : campaign_samples(scene)) {
      if (id.type != t) continue;
      const std::string path = sample_file(scene, id);
      if (!fs::exists(path)) continue;
      std::vector<StateRecord> states = RunFile::read_records(path);
      states.erase(states.begin(), states.begin() + std::min<size_t>(states.size(), first_program_stage(plan)));
      per_sample.push_back(std::move(states));
    }
    for (int k = first_program_stage(plan); k < int(plan.size()); ++k) {
      const size_t at = size_t(k - first_program_stage(plan));
      std::vector<double> phi, z;
      CampaignRow row;
      row.type = sample_type_name(t);
      row.branch = plan[k].branch;
      row.state = k;
      row.pressure = scene.reduced_pressure(plan[k].pressure);
      for (const auto& states : per_sample) {
        if (at >= states.size()) continue;
        phi.push_back(states[at].summary.phi);
        z.push_back(states[at].summary.z);
        row.equilibrated += states[at].equilibrated;
      }
      if (phi.empty()) continue;
      row.samples = int(phi.size());
      std::tie(row.phi_mean, row.phi_std) = mean_and_deviation(phi);
      std::tie(row.z_mean, row.z_std) = mean_and_deviation(z);
      rows.push_back(row);
    }
  }
  return rows;
}

std::string write_campaign_summary(const Scene& scene, const std::vector<CampaignRow>& rows) {
  const fs::path dir = scene.output.directory;
  const std::string csv = (dir / "campaign.csv").string(), h5 = (dir / "campaign.h5").string();
  {
    std::ofstream out(csv + ".tmp");
    out << "type,state,branch," << (scene.material.f0 > 0 ? "P_star" : "P_over_KN")
        << ",samples,equilibrated,phi_mean,phi_std,z_mean,z_std\n";
    for (const CampaignRow& r : rows)
      out << fmt::format("{},{},{},{:.6g},{},{},{:.8f},{:.8f},{:.6f},{:.6f}\n", r.type, r.state, r.branch, r.pressure,
                         r.samples, r.equilibrated, r.phi_mean, r.phi_std, r.z_mean, r.z_std);
    if (!out) throw std::runtime_error(csv + ": cannot be written");
  }
  fs::rename(csv + ".tmp", csv);
  write_h5(h5 + ".tmp", rows);
  fs::rename(h5 + ".tmp", h5);
  return csv;
}

}  // namespace cohdem
