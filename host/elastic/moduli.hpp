#pragma once
// Elastic moduli of an equilibrium state from its contact stiffness matrix (MODEL.md section 7):
// compliance under dsigma_1 and dsigma_2, C11, C22, C12, B and G, the Voigt and Reuss
// estimates, and the contact force increments under an isotropic pressure increment.
#include "host/elastic/stiffness_matrix.hpp"
#include "host/state/moduli_result.hpp"

namespace cohdem {

struct ModuliOptions {
  bool geometric = false;          // geometric terms of the pre-existing forces
  double pivot_tolerance = 1e-12;  // a pivot below this fraction of its diagonal entry: a zero mode
};

ModuliResult compute_moduli(const ElasticNetwork& net, const ModuliOptions& options);

}  // namespace cohdem
