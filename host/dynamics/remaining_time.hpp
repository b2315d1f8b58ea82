#pragma once
// The budget's bound of the progress lines: the pace so far, carried over the budget left (a state
// ends at the latest there). Progress lines only read it; nothing of a run depends on it. The
// estimate of the time left is host/protocol/remaining_estimate.hpp.
#include <algorithm>
#include <cmath>

namespace cohdem {

// Wall seconds the `left` units of a task take at the pace of the `done` units that took
// `elapsed` seconds (units: steps, simulated time, states). NaN before any unit is done: no pace
// yet. Never negative: a task past its budget has nothing left.
inline double remaining_seconds(double elapsed, double done, double left) {
  if (!(done > 0)) return NAN;
  return elapsed / done * std::max(0.0, left);
}

}  // namespace cohdem
