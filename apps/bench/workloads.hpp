#pragma once
// The benchmark workloads: the peer states of apps/bench/peers/lammps (unpacked into the build tree)
// and their contact laws.
#include <string>
#include <vector>

#include "kernels/contact_law.hpp"

namespace cohdem::app {

std::vector<std::string> split(const std::string& comma_separated);

// The peer data folder: the states CMake unpacked into this build tree.
std::string default_data_dir();

// The data file of one workload ("A", "A-cohesive", "B-cohesive": state A or B) at N disks.
std::string peer_state_file(const std::string& data_dir, const std::string& workload, int n);

// What is wrong with a benchmark's lists or data folder, naming the option; "" when nothing is.
std::string bench_input_problem(const std::string& data_dir, const std::string& workloads,
                                const std::string& sizes, const std::string& thread_counts);

// "A": the peer model (the model's material without adhesion, rolling as in the LAMMPS input);
// "A-cohesive", "B-cohesive": the model's default material with mu_R/a = 0.005.
ContactParams workload_params(const std::string& state);

}  // namespace cohdem::app
