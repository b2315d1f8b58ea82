#include "host/state_moduli.hpp"

#include <algorithm>

namespace cohdem {

double zero_force(const Scene& scene, double pressure) {
  return scene.equilibrium.force * std::max(scene.material.f0, pressure * scene.grains.d_max);
}

ModuliResult state_moduli(const Scene& scene, const SystemState& state, const ModuliOptions& options) {
  return compute_moduli(elastic_network(state, scene.contact_params(), zero_force(scene, state.pressure)), options);
}

}  // namespace cohdem
