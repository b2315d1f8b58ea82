#pragma once
// The stiffness matrix K of an elastic network, order 3 n + 3 for n active disks: per disk the
// displacement (u_x, u_y) relative to the affine field and the rotation theta, then the three
// cell strains in Voigt order, eps = (eps_11, eps_22, gamma = 2 eps_12). With
// r_ij -> (1 + E) r_ij + u_j - u_i, E = [[eps_11, gamma/2], [gamma/2, eps_22]], each bond deforms
// by (docs/NUMERICS.md, "Stiffness matrix")
//   normal      d_N = n . dr_ij,   tangential d_T = t . dr_ij - R_i theta_i - R_j theta_j,
//   rolling     d_R = theta_i - theta_j,
// and stores 1/2 (k_n d_N^2 + k_t d_T^2 + k_r d_R^2): K is the Hessian of that energy, so that
// K U is the generalized force the network opposes to U (on the strains: A times the stress
// decrease, compression positive).
#include <Eigen/Sparse>

#include "host/elastic/elastic_network.hpp"

namespace cohdem {

struct StiffnessOptions {
  // Geometric terms of the pre-existing normal forces, -(F_N / |r|) t t^T on dr_ij (the
  // symmetric part; the rotation of F_T, not symmetric, is left out).
  bool geometric = false;
  // Pins the translation of the first active disk (the two rigid translations are zero modes):
  // its two rows and columns are replaced by K_N on the diagonal.
  bool pin_translations = true;
};

// Degrees of freedom of an active disk and of the strains.
inline int dof_of(int active_disk, int component) { return 3 * active_disk + component; }
inline int strain_dof(const ElasticNetwork& net, int axis) { return 3 * net.active_count + axis; }
constexpr int kStrainDofs = 3;  // eps_11, eps_22, gamma
inline int dof_count(const ElasticNetwork& net) { return 3 * net.active_count + kStrainDofs; }

// The deformation (d_N, d_T, d_R) of a bond under the displacement vector U.
struct BondDeformation {
  double normal = 0, tangential = 0, rolling = 0;
};
BondDeformation bond_deformation(const ElasticNetwork& net, const Bond& b, const Eigen::VectorXd& u);

// Upper triangle of K, compressed by columns.
Eigen::SparseMatrix<double> stiffness_matrix(const ElasticNetwork& net, const StiffnessOptions& options);

}  // namespace cohdem
