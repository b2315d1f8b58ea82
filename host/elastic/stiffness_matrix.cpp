#include "host/elastic/stiffness_matrix.hpp"

#include <array>
#include <vector>

namespace cohdem {
namespace {

using Row = Eigen::Matrix<double, 1, 8>;  // over (u_i, theta_i, u_j, theta_j, eps_1, eps_2)

struct BondRows {
  Row normal, tangential, rolling, transverse;  // transverse: t . dr_ij, for the geometric term
};

BondRows rows_of(const Bond& b) {
  const double tx = -b.ny, ty = b.nx;
  BondRows r;
  r.normal << -b.nx, -b.ny, 0, b.nx, b.ny, 0, b.nx * b.rx, b.ny * b.ry;
  r.transverse << -tx, -ty, 0, tx, ty, 0, tx * b.rx, ty * b.ry;
  r.tangential = r.transverse;
  r.tangential(2) = -b.radius_i;
  r.tangential(5) = -b.radius_j;
  r.rolling << 0, 0, 1, 0, 0, -1, 0, 0;
  return r;
}

std::array<int, 8> local_dofs(const ElasticNetwork& net, const Bond& b) {
  const int ai = net.active[b.i], aj = net.active[b.j];
  return {dof_of(ai, 0), dof_of(ai, 1), dof_of(ai, 2),      dof_of(aj, 0),
          dof_of(aj, 1), dof_of(aj, 2), strain_dof(net, 0), strain_dof(net, 1)};
}

}  // namespace

BondDeformation bond_deformation(const ElasticNetwork& net, const Bond& b, const Eigen::VectorXd& u) {
  const BondRows r = rows_of(b);
  const std::array<int, 8> dofs = local_dofs(net, b);
  Eigen::Matrix<double, 8, 1> local;
  for (int k = 0; k < 8; ++k) local(k) = u(dofs[k]);
  return {r.normal.dot(local), r.tangential.dot(local), r.rolling.dot(local)};
}

Eigen::SparseMatrix<double> stiffness_matrix(const ElasticNetwork& net, const StiffnessOptions& options) {
  const int n = dof_count(net);
  // The blocks that many bonds share (a disk's own 3x3, a disk's coupling to the strains, the
  // strains' 2x2) are summed densely; only the i-j blocks become triplets (9 per bond).
  std::vector<Eigen::Matrix3d> own(net.active_count, Eigen::Matrix3d::Zero());
  std::vector<Eigen::Matrix<double, 3, 2>> to_strain(net.active_count, Eigen::Matrix<double, 3, 2>::Zero());
  Eigen::Matrix2d strains = Eigen::Matrix2d::Zero();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(9 * net.bonds.size() + 9 * net.active_count + 5);
  // The pinned translation (disk 0's dofs 0 and 1) keeps only the K_N put on its diagonal below.
  const bool pin = options.pin_translations && net.active_count > 0;
  const auto add = [&](int row, int col, double v) {
    if (!(pin && (row < 2 || col < 2))) triplets.emplace_back(row, col, v);
  };
  for (const Bond& b : net.bonds) {
    const BondRows r = rows_of(b);
    Eigen::Matrix<double, 8, 8> k = b.k_n * r.normal.transpose() * r.normal +
                                    b.k_t * r.tangential.transpose() * r.tangential +
                                    b.k_r * r.rolling.transpose() * r.rolling;
    if (options.geometric) k -= (b.f_n / b.distance) * r.transverse.transpose() * r.transverse;
    const int ai = net.active[b.i], aj = net.active[b.j];
    own[ai] += k.block<3, 3>(0, 0);
    own[aj] += k.block<3, 3>(3, 3);
    to_strain[ai] += k.block<3, 2>(0, 6);
    to_strain[aj] += k.block<3, 2>(3, 6);
    strains += k.block<2, 2>(6, 6);
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) add(dof_of(ai, a), dof_of(aj, c), k(a, 3 + c));
  }
  for (int d = 0; d < net.active_count; ++d) {
    for (int a = 0; a < 3; ++a) {
      for (int c = a; c < 3; ++c) add(dof_of(d, a), dof_of(d, c), own[d](a, c));
      for (int e = 0; e < 2; ++e) add(dof_of(d, a), strain_dof(net, e), to_strain[d](a, e));
    }
  }
  for (int a = 0; a < 2; ++a)
    for (int c = a; c < 2; ++c) add(strain_dof(net, a), strain_dof(net, c), strains(a, c));

  if (pin) {
    triplets.emplace_back(0, 0, net.k_n);
    triplets.emplace_back(1, 1, net.k_n);
  }
  Eigen::SparseMatrix<double> k(n, n);
  k.setFromTriplets(triplets.begin(), triplets.end());
  return k;
}

}  // namespace cohdem
