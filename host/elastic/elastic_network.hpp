#pragma once
// The linearized contact network of an equilibrium state (MODEL.md section 7, "Elastic moduli"):
// one bond per interacting pair with its geometry, static forces and stiffnesses. The stiffness
// matrix, the moduli and the force increments are all built from it.
#include <vector>

#include "host/state/system_state.hpp"
#include "kernels/contact_law.hpp"

namespace cohdem {

struct Bond {
  int i = 0, j = 0;       // disks, i < j
  int pair = 0;           // index in the state's contact list
  bool contact = true;    // h < 0; otherwise a distant attractive pair
  double nx = 1, ny = 0;  // unit normal from i to j
  double distance = 1;    // |r_ij|
  double rx = 1, ry = 0;  // r_j - r_i, nearest image
  double radius_i = 0.5, radius_j = 0.5;
  double k_n = 0, k_t = 0, k_r = 0;    // contact: K_N, K_T, K_R (K_R only with rolling resistance);
                                       // distant: -F0/D0, 0, 0
  double f_n = 0, f_t = 0, gamma = 0;  // static forces (F_N total, compression positive)
  double f_ne = 0;                     // elastic part of F_N, the bound of the Coulomb and rolling limits
};

struct ElasticNetwork {
  int disk_count = 0;
  // Per disk: its index among the disks of the matrix, or -1 for a rattler (cohesionless
  // states only: disks left with fewer than two force-carrying bonds, removed iteratively).
  std::vector<int> active;
  int active_count = 0;
  std::vector<Bond> bonds;        // bonds between active disks
  std::vector<int> at_threshold;  // bonds at their sliding or rolling threshold
  double area = 1;
  double phi = 0;                    // solid fraction of all disks
  double z = 0;                      // 2 N_c / N over all disks and interacting pairs
  double k_n = 0, k_t = 0, k_r = 0;  // the material's stiffnesses (K_R = 0 without rolling)
  bool rolling = false;
  int rattlers() const { return disk_count - active_count; }
};

// `zero_force`: |F_N| at or below it counts as carrying no force (rattler search). A bond is at
// its threshold when |F_T| >= mu F_N^e (1 - 1e-9), or |Gamma| >= mu_R F_N^e (1 - 1e-9), or the
// kernel flagged it sliding or at its rolling limit in the last evaluation.
ElasticNetwork elastic_network(const SystemState& state, const ContactParams& params, double zero_force);

}  // namespace cohdem
