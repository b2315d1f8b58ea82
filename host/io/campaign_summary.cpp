#include "host/io/campaign_summary.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "host/io/run_file_hdf5.hpp"

namespace cohdem {
namespace {

namespace fs = std::filesystem;
using namespace run_file_detail;

void write_h5(const std::string& path, const std::vector<CampaignRow>& rows) {
  init_hdf5();
  const Io io{path};
  Handle file =
      io.check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "creating the file");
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

// PATH.tmp renamed over PATH.
void move_into_place(const std::string& path) {
  std::error_code ec;
  fs::rename(path + ".tmp", path, ec);
  if (ec) unwritable(path, "cannot be replaced: " + ec.message());
}

}  // namespace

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
    if (!out) unwritable(csv, "cannot be written");
  }
  move_into_place(csv);
  write_h5(h5 + ".tmp", rows);
  move_into_place(h5);
  return csv;
}

}  // namespace cohdem
