#pragma once
// The benchmark workloads: the peer states of ../shared/peers/lammps/data and their contact laws.
#include <string>
#include <vector>

#include "kernels/contact_law.hpp"

namespace cohdem::app {

std::vector<std::string> split(const std::string& comma_separated);

// The peer data folder, found from the source tree or the working directory.
std::string default_data_dir();

// "A": the peer model (SPEC material without adhesion, rolling as in the LAMMPS input);
// "A-cohesive", "B-cohesive": SPEC's default material with mu_R/a = 0.005.
ContactParams workload_params(const std::string& state);

}  // namespace cohdem::app
