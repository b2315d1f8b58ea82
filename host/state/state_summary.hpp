#pragma once
// The structure of a state in a few numbers (MODEL.md section 7), stored with every state.
#include "host/state/state_record.hpp"

namespace cohdem {

// Phi, z, z+, z-, z0 and the distant pairs of a state; |F_N| <= zero_force counts as zero.
StateSummary summarize(const SystemState& state, double zero_force);

}  // namespace cohdem
