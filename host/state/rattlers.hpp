#pragma once
// Rattlers of a cohesionless state (MODEL.md section 7): disks left with fewer than two
// force-carrying contacts, found iteratively since removing one can unload its neighbours.
#include <vector>

namespace cohdem {

// Pairs (i[q], j[q]) with normal forces f_n[q]; |f_n| <= zero_force carries no force.
std::vector<bool> find_rattlers(const std::vector<int>& i, const std::vector<int>& j, const std::vector<double>& f_n,
                                int disk_count, double zero_force);

}  // namespace cohdem
