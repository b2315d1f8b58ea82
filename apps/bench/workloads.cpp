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

std::string default_data_dir() { return COHDEM_PEER_DATA_DIR; }

std::string peer_state_file(const std::string& data_dir, const std::string& workload, int n) {
  return data_dir + "/state" + workload.substr(0, 1) + "_" + std::to_string(n) + ".data";
}

std::string bench_input_problem(const std::string& data_dir, const std::string& workloads,
                                const std::string& sizes, const std::string& thread_counts) {
  const auto positive = [](const std::string& item) {
    return !item.empty() && item.size() < 10 && item.find_first_not_of("0123456789") == std::string::npos &&
           std::stoi(item) > 0;
  };
  const std::vector<std::string> states = split(workloads), ns = split(sizes), threads = split(thread_counts);
  if (states.empty()) return "--states '" + workloads + "' lists no workload";
  if (ns.empty()) return "--sizes '" + sizes + "' lists no N";
  if (threads.empty()) return "--thread-counts '" + thread_counts + "' lists no thread count";
  for (const std::string& s : states) {
    if (s != "A" && s != "A-cohesive" && s != "B-cohesive") {
      return "--states: unknown workload '" + s + "'; allowed: A, A-cohesive, B-cohesive";
    }
  }
  for (const std::string& t : threads) {
    if (!positive(t)) return "--thread-counts: '" + t + "' is not a positive whole number";
  }
  for (const std::string& n : ns) {
    if (!positive(n)) return "--sizes: '" + n + "' is not a positive whole number";
    for (const std::string& s : states) {
      const std::string file = peer_state_file(data_dir, s, std::stoi(n));
      if (!std::filesystem::is_regular_file(file)) {
        return "no peer state " + file + " (--data '" + data_dir +
               "'; the states of N = 1400, 5600 and 10976 unpack from apps/bench/peers/lammps/data.tar.xz when "
               "CMake configures)";
      }
    }
  }
  return "";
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
