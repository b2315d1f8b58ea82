#include "host/elastic/moduli.hpp"

#include <chrono>
#include <cmath>

#include "host/elastic/cholmod_solver.hpp"

namespace cohdem {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string describe_dof(const ElasticNetwork& net, int column) {
  static const char* kStrain[] = {"cell strain 11", "cell strain 22", "cell shear strain 12"};
  if (column >= 3 * net.active_count) return kStrain[column - 3 * net.active_count];
  const int active = column / 3;
  int disk = 0;
  while (net.active[disk] != active) ++disk;
  static const char* kComponent[] = {"x displacement", "y displacement", "rotation"};
  return "disk " + std::to_string(disk) + " " + kComponent[column % 3];
}

// Voigt and Reuss estimates of a network (MODEL.md section 7; averages over every bond).
void fill_estimates(const ElasticNetwork& net, ModuliResult& r) {
  r.bulk_voigt = 55.0 * net.z * net.phi * net.k_n / (112.0 * M_PI);
  r.shear_voigt = (net.k_n + net.k_t) / (2.0 * net.k_n) * r.bulk_voigt;
  double fn = 0, moment2 = 0;
  for (const Bond& b : net.bonds) {
    fn += b.f_n;
    moment2 += b.f_n * b.f_n + (net.k_n / net.k_t) * b.f_t * b.f_t;
    if (net.rolling) moment2 += (net.k_n / net.k_r) * b.gamma * b.gamma;
  }
  const double n = double(net.bonds.size());
  r.z2 = n > 0 && fn != 0 ? (moment2 / n) / ((fn / n) * (fn / n)) : INFINITY;
  r.bulk_reuss = 27.0 * net.z * net.phi * net.k_n / (56.0 * M_PI * r.z2);
}

}  // namespace

ModuliResult compute_moduli(const ElasticNetwork& net, const ModuliOptions& options) {
  ModuliResult r;
  r.bonds = int(net.bonds.size());
  r.rattlers = net.rattlers();
  r.dofs = dof_count(net);
  r.geometric = options.geometric;
  for (int b : net.at_threshold) r.threshold_pairs.push_back(net.bonds[b].pair);
  r.elastic = r.threshold_pairs.empty();
  fill_estimates(net, r);

  auto t0 = std::chrono::steady_clock::now();
  StiffnessOptions so;
  so.geometric = options.geometric;
  const Eigen::SparseMatrix<double> k = stiffness_matrix(net, so);
  r.assembly_seconds = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  CholmodSolver solver(options.pivot_tolerance);
  const Factorization f = solver.factorize(k);
  r.factorization_seconds = seconds_since(t0);
  r.smallest_pivot_ratio = f.smallest_pivot_ratio;
  r.factor_memory = solver.peak_memory();
  if (!f.positive_definite) {
    r.failed_column = f.failed_column;
    r.failed_dof = f.failed_column >= 0 ? describe_dof(net, f.failed_column) : "unknown";
    return r;
  }
  r.stable = true;

  // Columns: dsigma_1 = 1, dsigma_2 = 1, dsigma_6 = 1 (generalized forces A dsigma on the
  // strains), and the pressure increment dP = 1 (generalized forces -A on both normal strains: a
  // contraction).
  t0 = std::chrono::steady_clock::now();
  int strain[kStrainDofs];
  for (int a = 0; a < kStrainDofs; ++a) strain[a] = strain_dof(net, a);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(k.rows(), kStrainDofs + 1);
  for (int a = 0; a < kStrainDofs; ++a) rhs(strain[a], a) = net.area;
  rhs(strain[0], kStrainDofs) = rhs(strain[1], kStrainDofs) = -net.area;
  const Eigen::MatrixXd u = solver.solve(rhs);
  r.solve_seconds = seconds_since(t0);

  Eigen::Matrix3d s;
  for (int a = 0; a < kStrainDofs; ++a)
    for (int b = 0; b < kStrainDofs; ++b) s(a, b) = u(strain[a], b);
  s = 0.5 * (s + s.transpose()).eval();  // symmetric to rounding
  const Eigen::Matrix3d c = s.inverse();
  r.c11 = c(0, 0);
  r.c22 = c(1, 1);
  r.c12 = c(0, 1);
  r.c66 = c(2, 2);
  r.c16 = c(0, 2);
  r.c26 = c(1, 2);
  const Eigen::Matrix2d held = c.block<2, 2>(0, 0).inverse();  // the compliance with the shear held
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) r.compliance[a][b] = held(a, b);
  // The mean of C11 and C22: a sample is isotropic only statistically.
  r.bulk = 0.5 * (0.5 * (r.c11 + r.c22) + r.c12);
  r.shear = 0.5 * (0.5 * (r.c11 + r.c22) - r.c12);

  // The response to dP = 1 in the rectangular cell (its shear strain held): the free response
  // plus the shear-stress column that brings gamma back to zero.
  const Eigen::VectorXd pressure = u.col(kStrainDofs) - (u(strain[2], kStrainDofs) / u(strain[2], 2)) * u.col(2);
  for (const Bond& b : net.bonds) {
    const BondDeformation d = bond_deformation(net, b, pressure);
    double e =
        0.5 * (b.k_n * d.normal * d.normal + b.k_t * d.tangential * d.tangential + b.k_r * d.rolling * d.rolling);
    if (options.geometric) {
      const double transverse = d.tangential + b.radius_i * pressure(dof_of(net.active[b.i], 2)) +
                                b.radius_j * pressure(dof_of(net.active[b.j], 2));
      e -= 0.5 * (b.f_n / b.distance) * transverse * transverse;
    }
    r.pairs.push_back(b.pair);
    r.dfn.push_back(-b.k_n * d.normal);
    r.dft.push_back(-b.k_t * d.tangential);
    r.dgamma.push_back(-b.k_r * d.rolling);
    r.energy.push_back(e);
  }
  r.energy_fraction_95 = r.bonds > 0 ? double(most_loaded_bonds(r.energy, 0.95).size()) / r.bonds : 0.0;
  return r;
}

}  // namespace cohdem
