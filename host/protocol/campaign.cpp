#include "host/protocol/campaign.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <tuple>

#include "host/io/run_file.hpp"
#include "host/state/statistics.hpp"

namespace cohdem {

namespace fs = std::filesystem;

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
    // Each sample's states by the stage they close (a failed path state's path has no more).
    std::vector<std::map<int, StateRecord>> per_sample;
    for (const SampleId& id : campaign_samples(scene)) {
      if (id.type != t) continue;
      const std::string path = sample_file(scene, id);
      if (!RunFile::present(path)) continue;
      std::map<int, StateRecord> states;
      for (StateRecord& r : RunFile::read_records(path)) states.emplace(r.stage, std::move(r));
      per_sample.push_back(std::move(states));
    }
    for (int k = first_program_stage(plan); k < int(plan.size()); ++k) {
      std::vector<double> phi, z;
      CampaignRow row;
      row.type = sample_type_name(t);
      row.branch = branch_name(plan[k].branch);
      row.state = k;
      row.pressure = scene.reduced_pressure(plan[k].pressure);
      for (const auto& states : per_sample) {
        const auto at = states.find(k);
        if (at == states.end()) continue;
        phi.push_back(at->second.summary.phi);
        z.push_back(at->second.summary.z);
        row.equilibrated += at->second.equilibrated;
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

}  // namespace cohdem
