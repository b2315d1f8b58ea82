#pragma once
// The body of rebuild_needed (neighbor_list.hpp): compiled once in neighbor_list.cpp on CPU
// backends, inline on CUDA (serial_shared.hpp).
#include "neighbor_list.hpp"

namespace cohdem {

COHDEM_SERIAL bool rebuild_needed(double max_displacement, const PeriodicCell& cell, const PeriodicCell& reference,
                                  double cutoff, double skin) {
  double strain = 0.0;
  for (int a = 0; a < 2; ++a) strain = dm::max(strain, dm::abs(cell.length[a] / reference.length[a] - 1.0));
  // A change of tilt moves r_x by (d tilt / L2) r_y, on top of the stretches.
  if (cell.tilt != reference.tilt) strain += dm::abs(cell.tilt - reference.tilt) / cell.length[1];
  return 2.0 * max_displacement + strain * cutoff > skin;
}

}  // namespace cohdem
