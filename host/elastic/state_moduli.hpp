#pragma once
// The moduli of a saved state under its scene's material: the glue between the run file, the
// scene and host/elastic/moduli.hpp, shared by `cohdem moduli` and the loading programs.
#include "host/elastic/moduli.hpp"
#include "host/scene/scene.hpp"

namespace cohdem {

ModuliResult state_moduli(const Scene& scene, const SystemState& state, const ModuliOptions& options);

}  // namespace cohdem
