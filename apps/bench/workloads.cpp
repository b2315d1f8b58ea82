#include "bench/workloads.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace cohdem::app {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) if (!item.empty()) out.push_back(item);
  return out;
}

std::string default_data_dir() {
  for (const char* c : {COHDEM_SOURCE_DIR "/../shared/peers/lammps/data", "../shared/peers/lammps/data",
                        "shared/peers/lammps/data"}) {
    if (std::filesystem::exists(c)) return c;
  }
  return "../shared/peers/lammps/data";
}

ContactParams workload_params(const std::string& state) {
  ContactParams p;
  const double l = std::log(0.015);
  p.zeta = -l / std::sqrt(M_PI * M_PI + l * l);
  p.k_r = 1e-4 * p.k_n;
  if (state == "A") {
    p.f0 = 0.0;
    p.mu_r = 0.01;
  } else {
    p.f0 = 1.0;
    p.mu_r = 0.005;
  }
  return p;
}

}  // namespace cohdem::app
