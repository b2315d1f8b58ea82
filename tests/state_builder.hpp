#pragma once
// Hand-built states for the host-layer tests: disks in a square cell and pairs with given forces.
#include <array>
#include <cmath>
#include <vector>

#include "host/state/system_state.hpp"
#include "kernels/contact_law.hpp"

namespace cohdem::test {

// Disks (x, y, diameter) in an l x l cell; `reduced`: x and y are given in [0, 1).
inline SystemState disks_in_cell(double l, const std::vector<std::array<double, 3>>& disks, bool reduced) {
  SystemState st;
  st.cell.length[0] = st.cell.length[1] = l;
  st.particles.resize(int(disks.size()));
  for (std::size_t k = 0; k < disks.size(); ++k) {
    st.particles.sx[k] = reduced ? disks[k][0] : disks[k][0] / l;
    st.particles.sy[k] = reduced ? disks[k][1] : disks[k][1] / l;
    st.particles.diameter[k] = disks[k][2];
    // Disks of unit density, so that the state is one a run file accepts (state_checks.hpp).
    st.particles.mass[k] = 0.25 * M_PI * disks[k][2] * disks[k][2];
    st.particles.inertia[k] = st.particles.mass[k] * disks[k][2] * disks[k][2] / 8.0;
  }
  return st;
}

// A pair (i < j, in (i, j) order) with normal force f and no history.
inline void add_pair(SystemState& st, int i, int j, double f, unsigned char state = kContact) {
  const int q = st.contacts.add_pair(i, j, state);
  st.contacts.normal_force[q] = f;
}

}  // namespace cohdem::test
