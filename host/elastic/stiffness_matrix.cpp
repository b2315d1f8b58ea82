#include "host/elastic/stiffness_matrix.hpp"

#include <array>
#include <vector>

namespace cohdem {
namespace {

constexpr int kLocal = 6 + kStrainDofs;
using Row = Eigen::Matrix<double, 1, kLocal>;  // over (u_i, theta_i, u_j, theta_j, eps_11, eps_22, gamma)

struct BondRows {
  Row normal, tangential, rolling, transverse;  // transverse: t . dr_ij, for the geometric term
};

// d(e . dr_ij) for a unit vector e: -e on u_i, e on u_j, and e . (dE r) on the strains.
Row along(double ex, double ey, const Bond& b) {
  Row r;
  r << -ex, -ey, 0, ex, ey, 0, ex * b.rx, ey * b.ry, 0.5 * (ex * b.ry + ey * b.rx);
  return r;
}

BondRows rows_of(const Bond& b) {
  BondRows r;
  r.normal = along(b.nx, b.ny, b);
  r.transverse = along(-b.ny, b.nx, b);
  r.tangential = r.transverse;
  r.tangential(2) = -b.radius_i;
  r.tangential(5) = -b.radius_j;
  r.rolling = Row::Zero();
  r.rolling(2) = 1;
  r.rolling(5) = -1;
  return r;
}

std::array<int, kLocal> local_dofs(const ElasticNetwork& net, const Bond& b) {
  const int ai = net.active[b.i], aj = net.active[b.j];
  return {dof_of(ai, 0), dof_of(ai, 1),      dof_of(ai, 2),      dof_of(aj, 0),     dof_of(aj, 1),
          dof_of(aj, 2), strain_dof(net, 0), strain_dof(net, 1), strain_dof(net, 2)};
}

}  // namespace

BondDeformation bond_deformation(const ElasticNetwork& net, const Bond& b, const Eigen::VectorXd& u) {
  const BondRows r = rows_of(b);
  const std::array<int, kLocal> dofs = local_dofs(net, b);
  Eigen::Matrix<double, kLocal, 1> local;
  for (int k = 0; k < kLocal; ++k) local(k) = u(dofs[k]);
  return {r.normal.dot(local), r.tangential.dot(local), r.rolling.dot(local)};
}

Eigen::SparseMatrix<double> stiffness_matrix(const ElasticNetwork& net, const StiffnessOptions& options) {
  const int n = dof_count(net);
  // The blocks that many bonds share (a disk's own 3x3, a disk's coupling to the strains, the
  // strains' 3x3) are summed densely; only the i-j blocks become triplets (9 per bond).
  std::vector<Eigen::Matrix3d> own(net.active_count, Eigen::Matrix3d::Zero());
  using ToStrain = Eigen::Matrix<double, 3, kStrainDofs>;
  std::vector<ToStrain> to_strain(net.active_count, ToStrain::Zero());
  Eigen::Matrix3d strains = Eigen::Matrix3d::Zero();
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(9 * net.bonds.size() + 15 * net.active_count + 8);
  // The pinned translation (disk 0's dofs 0 and 1) keeps only the K_N put on its diagonal below.
  const bool pin = options.pin_translations && net.active_count > 0;
  const auto add = [&](int row, int col, double v) {
    if (!(pin && (row < 2 || col < 2))) triplets.emplace_back(row, col, v);
  };
  for (const Bond& b : net.bonds) {
    const BondRows r = rows_of(b);
    Eigen::Matrix<double, kLocal, kLocal> k = b.k_n * r.normal.transpose() * r.normal +
                                              b.k_t * r.tangential.transpose() * r.tangential +
                                              b.k_r * r.rolling.transpose() * r.rolling;
    if (options.geometric) k -= (b.f_n / b.distance) * r.transverse.transpose() * r.transverse;
    const int ai = net.active[b.i], aj = net.active[b.j];
    own[ai] += k.block<3, 3>(0, 0);
    own[aj] += k.block<3, 3>(3, 3);
    to_strain[ai] += k.block<3, kStrainDofs>(0, 6);
    to_strain[aj] += k.block<3, kStrainDofs>(3, 6);
    strains += k.block<kStrainDofs, kStrainDofs>(6, 6);
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) add(dof_of(ai, a), dof_of(aj, c), k(a, 3 + c));
  }
  for (int d = 0; d < net.active_count; ++d) {
    for (int a = 0; a < 3; ++a) {
      for (int c = a; c < 3; ++c) add(dof_of(d, a), dof_of(d, c), own[d](a, c));
      for (int e = 0; e < kStrainDofs; ++e) add(dof_of(d, a), strain_dof(net, e), to_strain[d](a, e));
    }
  }
  for (int a = 0; a < kStrainDofs; ++a)
    for (int c = a; c < kStrainDofs; ++c) add(strain_dof(net, a), strain_dof(net, c), strains(a, c));

  if (pin) {
    triplets.emplace_back(0, 0, net.k_n);
    triplets.emplace_back(1, 1, net.k_n);
  }
  Eigen::SparseMatrix<double> k(n, n);
  k.setFromTriplets(triplets.begin(), triplets.end());
  return k;
}

}  // namespace cohdem
