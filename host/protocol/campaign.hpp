#pragma once
// The campaign of a scene: its samples (types x seeds) and, read from their run files, the rows of
// its summary over samples (io/campaign_summary.hpp writes them).
#include <string>
#include <vector>

#include "host/io/campaign_summary.hpp"
#include "host/protocol/sample_run.hpp"
#include "host/scene/scene.hpp"

namespace cohdem {

// Every type of the scene, each with seeds seed, seed + 1, ..., in that order.
std::vector<SampleId> campaign_samples(const Scene& scene);

// Rows for every program state reached by at least one sample, read from the run files.
std::vector<CampaignRow> campaign_rows(const Scene& scene);

}  // namespace cohdem
