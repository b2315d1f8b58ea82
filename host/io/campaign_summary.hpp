#pragma once
// The campaign summary over samples of the loading program's states, Phi(P) and z(P) with
// sample-to-sample standard deviations: campaign.csv and campaign.h5 (docs/FILE_FORMAT.md).
#include <string>
#include <vector>

#include "host/scene/scene.hpp"

namespace cohdem {

struct CampaignRow {
  std::string type, branch;
  int state = 0;                                            // index in the sample's plan
  double pressure = 0;                                      // reduced (P* or P/K_N)
  int samples = 0;                                          // samples that reached this state
  int equilibrated = 0;                                     // of which equilibrated
  double phi_mean = 0, phi_std = 0, z_mean = 0, z_std = 0;  // std: sample (n - 1), 0 for one sample
};

// Writes OUTPUT_DIRECTORY/campaign.csv and campaign.h5 (each written aside, then renamed into
// place). Returns the CSV path; throws OutputError (file_errors.hpp) naming the file that could
// not be written.
std::string write_campaign_summary(const Scene& scene, const std::vector<CampaignRow>& rows);

}  // namespace cohdem
