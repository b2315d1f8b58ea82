#include "host/elastic/state_moduli.hpp"

namespace cohdem {

ModuliResult state_moduli(const Scene& scene, const SystemState& state, const ModuliOptions& options) {
  return compute_moduli(elastic_network(state, scene.contact_params(), scene.zero_force(state.pressure)), options);
}

}  // namespace cohdem
