#include "host/protocol/campaign.hpp"

#include <algorithm>
#include <filesystem>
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
      row.branch = branch_name(plan[k].branch);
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

}  // namespace cohdem
