#pragma once
// The moduli of a saved state under its scene's material: the glue between the run file, the
// scene and host/moduli.hpp, shared by `cohdem moduli` and the loading programs.
#include "host/moduli.hpp"
#include "host/scene.hpp"

namespace cohdem {

// |F_N| at or below this counts as zero (z0, rattlers): the force tolerance of the scene's
// equilibrium criterion, 1e-5 F1 by default.
double zero_force(const Scene& scene, double pressure);

ModuliResult state_moduli(const Scene& scene, const SystemState& state, const ModuliOptions& options);

}  // namespace cohdem
