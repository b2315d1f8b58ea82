#pragma once
// What a state must satisfy before anything uses it: the checks every array read from a file
// (run file, LAMMPS data file) passes, so that a damaged file is reported, never simulated,
// analysed or drawn (an index out of range would be read out of bounds, a zero mass divides).
#include <string>

#include "host/state/system_state.hpp"

namespace cohdem {

// The first problem of the state, e.g. "contacts.j[5] = 1000000 is outside [0, 1400)", or ""
// when it has none. Checked: the columns of each group have one length; there is at least one
// disk; every value is finite; diameters, masses, moments of inertia and cell lengths are
// positive; reduced positions lie in [0, 1); each pair has 0 <= i < j < N, pairs are sorted by
// (i, j) without repeats, and their state is a non-zero bit set of ContactState.
std::string state_problem(const SystemState& state);

}  // namespace cohdem
