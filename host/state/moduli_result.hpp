#pragma once
// The elastic moduli of one state and the force increments of its elastic response, as
// computed (host/elastic/moduli.hpp) and stored with the state in the run file.
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <string>
#include <vector>

namespace cohdem {

struct ModuliResult {
  // Stability: false when the factorization failed; then only the fields up to `failed_dof`
  // and the estimates are set.
  bool stable = false;
  int failed_column = -1;
  std::string failed_dof;  // e.g. "disk 17 rotation" or "cell strain 1"
  double smallest_pivot_ratio = 0;
  // Elasticity: no bond at its sliding or rolling threshold.
  bool elastic = true;
  std::vector<int> threshold_pairs;  // contact-list indices of the bonds at their threshold
  int bonds = 0, rattlers = 0, dofs = 0;
  // Moduli: C is the stiffness of the cell strains per unit area, the stress increment
  // (compression positive) per unit contraction, in Voigt order (eps_11, eps_22, gamma =
  // 2 eps_12): the full 2D tensor C11, C22, C12, C66, C16, C26. The compliance S is that of
  // the rectangular cell, whose shear is held: the inverse of C's normal 2x2 block. Bulk and
  // shear are the isotropic readings of that block, (C11 + C22)/4 +- C12/2; C66 is the shear
  // modulus measured directly.
  double c11 = 0, c22 = 0, c12 = 0, bulk = 0, shear = 0;
  double c66 = 0, c16 = 0, c26 = 0;
  double compliance[2][2] = {{0, 0}, {0, 0}};
  // Estimates of MODEL.md section 7.
  double bulk_voigt = 0, shear_voigt = 0, bulk_reuss = 0, z2 = 0;
  // Response to an isotropic pressure increment dP = 1: per bond (the state's contact-list
  // order of `pairs`), the increments of F_N, F_T and Gamma and the elastic energy.
  std::vector<int> pairs;
  std::vector<double> dfn, dft, dgamma, energy;
  double energy_fraction_95 = 0;  // fraction of bonds carrying 95% of that energy
  bool geometric = false;         // computed with the geometric terms
  // Costs.
  double assembly_seconds = 0, factorization_seconds = 0, solve_seconds = 0;
  std::size_t factor_memory = 0;  // peak bytes allocated by CHOLMOD
};

// The bonds, by decreasing energy, whose energies add up to `fraction` of the total: the
// `energy_fraction_95` of the moduli, and the contacts the force-increment picture draws.
inline std::vector<int> most_loaded_bonds(const std::vector<double>& energy, double fraction) {
  std::vector<int> order(energy.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return energy[a] > energy[b]; });
  const double total = std::accumulate(energy.begin(), energy.end(), 0.0);
  double sum = 0;
  std::size_t count = 0;
  while (count < order.size() && sum < fraction * total) sum += energy[order[count++]];
  order.resize(count);
  return order;
}

}  // namespace cohdem
