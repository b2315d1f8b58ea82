#pragma once
// Stops a run at the first NaN or infinity of its dynamics, so that nothing non-finite is ever
// saved. Every step checks the few numbers the host reads anyway (the step's totals, the cell,
// the stress); a NaN or an infinity anywhere in the particles reaches them within the step
// (the kinetic energy and the virial are sums over every disk and pair). Only when one fails
// are the particles copied to the host, to name the first disk at fault.
#include <stdexcept>
#include <string>

#include "host/state/system_state.hpp"
#include "kernels/dem_core.hpp"

namespace cohdem {

// The dynamics produced a NaN or an infinity (or a state holding one was about to be saved);
// the message names the step, the quantity and the disk. `cohdem run` exits with status 4.
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws NumericalFailure when a total of step `step`, the cell or the stress is not finite.
void check_finite_step(long long step, const StepTotals& totals, const CellState& cell, const double (&stress)[2][2],
                       const Particles& particles);

// Throws NumericalFailure when the state a simulation starts from holds a NaN or an infinity
// (a damaged run file): caught on the host, before the kernels see it.
void check_finite_start(const SystemState& state);

// The first non-finite value of a state, e.g. "particles.vx[12] = nan", or "" when all are finite.
std::string first_non_finite(const SystemState& state);

}  // namespace cohdem
