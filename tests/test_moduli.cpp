// The stiffness matrix and the moduli against MODEL.md section 7's analytic checks, finite
// differences of the engine's own contact kernel, stability and the Voigt and Reuss bounds.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <random>

#include "apps/state_observers.hpp"
#include "host/elastic/moduli.hpp"
#include "host/elastic/state_moduli.hpp"
#include "host/io/run_file.hpp"
#include "host/pictures/state_picture.hpp"
#include "host/protocol/sample_run.hpp"
#include "host_setup.hpp"
#include "kernels/pair_forces.hpp"
#include "kernels/snapshot.hpp"

namespace cohdem {
namespace {

ContactParams cohesionless_params(double k_t_over_k_n, double mu_r) {
  ContactParams p;
  p.k_n = 1e5;
  p.k_t = k_t_over_k_n * p.k_n;
  p.k_r = 1e-4 * p.k_n;
  p.f0 = 0.0;
  p.mu_r = mu_r;
  return p;
}

// Disks at the given reduced positions; every overlapping pair becomes a contact with its
// elastic normal force (adhesion subtracted), no tangential force or rolling moment.
SystemState disks_in_contact(const std::vector<double>& sx, const std::vector<double>& sy, const std::vector<double>& d,
                             double l1, double l2, const ContactParams& p) {
  SystemState st;
  const int n = int(sx.size());
  st.particles.resize(n);
  st.particles.sx = sx;
  st.particles.sy = sy;
  st.particles.diameter = d;
  for (int k = 0; k < n; ++k) {
    st.particles.mass[k] = d[k] * d[k];
    st.particles.inertia[k] = st.particles.mass[k] * d[k] * d[k] / 8;
  }
  st.cell.length[0] = l1;
  st.cell.length[1] = l2;
  PeriodicCell cell;
  cell.length[0] = l1;
  cell.length[1] = l2;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      double rx, ry;
      cell.separation(sx[i], sy[i], sx[j], sy[j], rx, ry);
      const double h = std::hypot(rx, ry) - 0.5 * (d[i] + d[j]);
      if (h >= 0) continue;
      const int q = st.contacts.add_pair(i, j, kContact);
      st.contacts.normal_force[q] = -p.k_n * h - p.f0;
    }
  }
  return st;
}

// Triangular lattice of nx by ny equal disks of diameter 1 at spacing `spacing` (ny even).
SystemState triangular_lattice(int nx, int ny, double spacing, const ContactParams& p) {
  std::vector<double> sx, sy, d;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      sx.push_back((i + 0.5 * (j % 2) + 0.25) / nx);
      sy.push_back((j + 0.5) / ny);
      d.push_back(1.0);
    }
  }
  return disks_in_contact(sx, sy, d, nx * spacing, ny * spacing * std::sqrt(3.0) / 2, p);
}

TEST(Moduli, TriangularLatticeRespondsAffinely) {
  const ContactParams p = cohesionless_params(0.5, 0.0);
  const ElasticNetwork net = elastic_network(triangular_lattice(8, 8, 1.0 - 1e-4, p), p, 1e-9);
  ASSERT_EQ(net.rattlers(), 0);
  ASSERT_EQ(int(net.bonds.size()), 3 * 64);
  const ModuliResult r = compute_moduli(net, {});
  ASSERT_TRUE(r.stable) << r.failed_dof;
  EXPECT_TRUE(r.elastic);
  const double b = std::sqrt(3.0) * p.k_n / 2;
  const double g = (p.k_n + p.k_t) / (2 * p.k_n) * b;
  EXPECT_NEAR(r.bulk / b, 1.0, 1e-8);
  EXPECT_NEAR(r.shear / g, 1.0, 1e-8);
  EXPECT_NEAR(r.c11 / r.c22, 1.0, 1e-8);
  // The full tensor of an isotropic medium: C11 = C22 = B + G, C12 = B - G, C66 = G, no coupling
  // of shear and normal strains.
  EXPECT_NEAR(r.c11 / (b + g), 1.0, 1e-8);
  EXPECT_NEAR(r.c12 / (b - g), 1.0, 1e-8);
  EXPECT_NEAR(r.c66 / g, 1.0, 1e-8);
  EXPECT_NEAR(r.c16 / b, 0.0, 1e-8);
  EXPECT_NEAR(r.c26 / b, 0.0, 1e-8);
  // An affine response loads every bond alike: each carries 1/192 of the energy.
  EXPECT_NEAR(r.energy_fraction_95, std::ceil(0.95 * 192) / 192, 1e-12);
}

// A straight chain of n equal disks, condensed onto its end disks (Schur complement), against
// one contact of radius (n - 1) R with the compliances of MODEL.md section 7.
Eigen::MatrixXd dense_disk_block(const ElasticNetwork& net) {
  StiffnessOptions o;
  o.pin_translations = false;
  const Eigen::SparseMatrix<double> upper = stiffness_matrix(net, o);
  const Eigen::SparseMatrix<double> symmetric = upper.selfadjointView<Eigen::Upper>();
  const Eigen::MatrixXd full(symmetric);
  const int n = 3 * net.active_count;  // the strains are held fixed
  return full.topLeftCorner(n, n);
}

ElasticNetwork straight_chain(int n, double radius, double k_n, double k_t, double k_r) {
  ElasticNetwork net;
  net.disk_count = net.active_count = n;
  for (int k = 0; k < n; ++k) net.active.push_back(k);
  net.area = 100.0 * n * 100.0 * n;
  net.k_n = k_n;
  net.k_t = k_t;
  net.k_r = k_r;
  net.rolling = true;
  for (int k = 0; k + 1 < n; ++k) {
    Bond b;
    b.i = k;
    b.j = k + 1;
    b.pair = k;
    b.distance = b.rx = 2 * radius;
    b.radius_i = b.radius_j = radius;
    b.k_n = k_n;
    b.k_t = k_t;
    b.k_r = k_r;
    net.bonds.push_back(b);
  }
  return net;
}

TEST(Moduli, StraightChainCondensesOntoOneContact) {
  const double radius = 0.5, k_n = 1e5, k_t = 0.7e5, k_r = 10.0;
  for (int n = 2; n <= 10; ++n) {
    const Eigen::MatrixXd k = dense_disk_block(straight_chain(n, radius, k_n, k_t, k_r));
    const int m = 3 * n;
    std::vector<int> ends = {0, 1, 2, m - 3, m - 2, m - 1}, inner;
    for (int d = 3; d < m - 3; ++d) inner.push_back(d);
    Eigen::MatrixXd condensed = k(ends, ends);
    if (!inner.empty()) condensed -= k(ends, inner) * k(inner, inner).ldlt().solve(k(inner, ends));

    const double kn = k_n / (n - 1), kr = k_r / (n - 1);
    const double kt = 1.0 / ((n - 1) / k_t + (n - 1) * n * (n - 2) * radius * radius / (3 * k_r));
    const Eigen::MatrixXd single = dense_disk_block(straight_chain(2, (n - 1) * radius, kn, kt, kr));
    EXPECT_LT((condensed - single).norm() / single.norm(), 1e-8) << "n = " << n;
    // The compliances one by one: a unit relative displacement of the far disk.
    const auto stiffness_along = [&](const Eigen::MatrixXd& a, int dof) { return a(dof, dof); };
    EXPECT_NEAR(stiffness_along(condensed, 3) / kn, 1.0, 1e-8) << "normal, n = " << n;
    EXPECT_NEAR(stiffness_along(condensed, 5) / (kr + kt * std::pow((n - 1) * radius, 2)), 1.0, 1e-8)
        << "rotation, n = " << n;
  }
}

// Cohesive lattice with one disk removed and a small disk in the hole touching one neighbour:
// without rolling resistance it can roll on it (a zero mode), with it it is held.
SystemState lattice_with_dangling_disk(const ContactParams& p, int* dangling) {
  SystemState lattice = triangular_lattice(6, 6, 1.0 - 1e-4, p);
  std::vector<double> sx = lattice.particles.sx, sy = lattice.particles.sy, d = lattice.particles.diameter;
  const int hole = 14;       // row 2, column 2
  const int neighbour = 15;  // to its right
  const double l1 = lattice.cell.length[0], l2 = lattice.cell.length[1];
  const double reach = 0.5 * (1.0 + 0.5) - 1e-4;  // overlaps its neighbour by 1e-4
  sx[hole] = sx[neighbour] - reach / l1;
  sy[hole] = sy[neighbour];
  d[hole] = 0.5;
  *dangling = hole;
  return disks_in_contact(sx, sy, d, l1, l2, p);
}

TEST(Moduli, ADiskHeldByOneContactWithoutRollingResistanceIsUnstable) {
  ContactParams p = cohesionless_params(1.0, 0.0);
  p.f0 = 1.0;  // cohesive: no rattler is removed
  int dangling = -1;
  const SystemState st = lattice_with_dangling_disk(p, &dangling);
  const ElasticNetwork net = elastic_network(st, p, 1e-9);
  int bonds_of_dangling = 0;
  for (const Bond& b : net.bonds) bonds_of_dangling += (b.i == dangling || b.j == dangling);
  ASSERT_EQ(bonds_of_dangling, 1);
  const ModuliResult r = compute_moduli(net, {});
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.failed_dof.rfind("disk " + std::to_string(dangling) + " ", 0), 0u) << r.failed_dof;
  EXPECT_EQ(r.bulk, 0.0);  // no numbers from an unstable state

  p.mu_r = 0.005;  // rolling resistance holds it
  const ModuliResult held = compute_moduli(elastic_network(st, p, 1e-9), {});
  EXPECT_TRUE(held.stable) << held.failed_dof;
  EXPECT_GT(held.bulk, 0.0);
}

TEST(Moduli, ContactsAtTheirThresholdAreListedAndTheModuliFlagged) {
  ContactParams p = cohesionless_params(1.0, 0.005);
  SystemState st = triangular_lattice(6, 6, 1.0 - 1e-4, p);
  const double fne = st.contacts.normal_force[3];
  st.contacts.tangential_force[3] = p.mu * fne;         // at the Coulomb bound
  st.contacts.rolling_moment[7] = -p.mu_r * fne;        // at the rolling bound
  st.contacts.tangential_force[9] = 0.99 * p.mu * fne;  // strictly inside
  const ModuliResult r = compute_moduli(elastic_network(st, p, 1e-9), {});
  EXPECT_TRUE(r.stable);
  EXPECT_FALSE(r.elastic);
  EXPECT_EQ(r.threshold_pairs, (std::vector<int>{3, 7}));
}

// --- finite differences through the engine's contact kernel --------------------------------

// Generalized force increments (per active disk: force x, y, torque; then sum_c dF_c^a r0_c^a on
// the normal strains and sum_c (dF_c^x r0_c^y + dF_c^y r0_c^x) / 2 on the shear)
// that the contact kernel computes when the disks move by U (displacements and rotations, dt = 1)
// and the cell's normal strains by U's strain entries (its shear entry zero), minus the rotation of the static
// tangential forces (a geometric term the symmetric matrix leaves out).
Eigen::VectorXd kernel_increments(const SystemState& st, const ElasticNetwork& net, ContactParams p,
                                  const Eigen::VectorXd& u) {
  p.mu = 1e6;  // nothing slides or rolls: the increments are elastic, like the matrix
  if (p.mu_r > 0.0) p.mu_r = 1e6;
  p.zeta = p.zeta_t = p.zeta_r = 0.0;
  const int n = st.particles.size();
  const double eps[2] = {u(strain_dof(net, 0)), u(strain_dof(net, 1))};
  const auto evaluate = [&](bool moved) {
    ParticleSnapshot ps = st.particles;
    for (int k = 0; k < n; ++k) {
      const int a = net.active[k];
      const double ux = a >= 0 && moved ? u(dof_of(a, 0)) : 0.0, uy = a >= 0 && moved ? u(dof_of(a, 1)) : 0.0;
      const double e0 = moved ? eps[0] : 0.0, e1 = moved ? eps[1] : 0.0;
      ps.sx[k] += ux / (st.cell.length[0] * (1 + e0));
      ps.sy[k] += uy / (st.cell.length[1] * (1 + e1));
      ps.vx[k] = ux;
      ps.vy[k] = uy;
      ps.omega[k] = a >= 0 && moved ? u(dof_of(a, 2)) : 0.0;
    }
    Particles particles;
    copy_to_device(ps, particles);
    const auto predicted =
        Kokkos::subview(particles.kinematics(), Kokkos::ALL(),
                        std::make_pair(int(KinematicsColumn::kPredictedVx), int(KinematicsColumn::kPredictedVy) + 1));
    Kokkos::deep_copy(predicted, 0.0);
    Contacts contacts;
    copy_to_device(st.contacts, n, contacts);
    compute_pair_constants(p, particles, contacts);
    PeriodicCell cell;
    for (int a = 0; a < 2; ++a) {
      cell.length[a] = st.cell.length[a] * (1 + (moved ? eps[a] : 0.0));
      cell.strain_rate[a] = moved ? eps[a] : 0.0;
    }
    PartialsView partials("partials", chunk_count(contacts.size()), kPairSlots);
    compute_pair_forces(p, particles, contacts, cell, 1.0, partials);
    struct Out {
      decltype(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), contacts.pair_force())) f;
      decltype(Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), contacts.torque_on_first())) ti, tj;
    };
    return Out{Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), contacts.pair_force()),
               Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), contacts.torque_on_first()),
               Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), contacts.torque_on_second())};
  };
  const auto before = evaluate(false), after = evaluate(true);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(dof_count(net));
  for (const Bond& b : net.bonds) {
    const int q = b.pair, ai = net.active[b.i], aj = net.active[b.j];
    double dfx = after.f(q, 0) - before.f(q, 0), dfy = after.f(q, 1) - before.f(q, 1);
    // Rotation of the static F_T with the bond: -F_T (t . dr / |r|) n on j.
    const double tx = -b.ny, ty = b.nx;
    const double drx = u(dof_of(aj, 0)) - u(dof_of(ai, 0)) + eps[0] * b.rx;
    const double dry = u(dof_of(aj, 1)) - u(dof_of(ai, 1)) + eps[1] * b.ry;
    const double turn = (tx * drx + ty * dry) / b.distance;
    dfx += b.f_t * turn * b.nx;
    dfy += b.f_t * turn * b.ny;
    g(dof_of(aj, 0)) += dfx;
    g(dof_of(aj, 1)) += dfy;
    g(dof_of(ai, 0)) -= dfx;
    g(dof_of(ai, 1)) -= dfy;
    g(dof_of(ai, 2)) += after.ti(q) - before.ti(q);
    g(dof_of(aj, 2)) += after.tj(q) - before.tj(q);
    g(strain_dof(net, 0)) += dfx * b.rx;
    g(strain_dof(net, 1)) += dfy * b.ry;
    g(strain_dof(net, 2)) += 0.5 * (dfx * b.ry + dfy * b.rx);  // the symmetric shear's generalized force
  }
  return g;
}

// Relative mismatch between the kernel's increments and -K U for a field of amplitude `scale`.
double mismatch(const SystemState& st, const ContactParams& p, double scale, std::uint64_t seed) {
  const ElasticNetwork net = elastic_network(st, p, 1e-12);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd u(dof_count(net));
  for (int k = 0; k < u.size(); ++k) u(k) = scale * uniform(rng);
  // The kernel's cell shears along x only (an upper-triangular h), a symmetric shear strain plus a
  // rotation; the shear column is checked through the engine's relaxations instead
  // (test_sheared_cell.cpp).
  u(strain_dof(net, 2)) = 0.0;
  StiffnessOptions o;
  o.geometric = true;
  o.pin_translations = false;
  const Eigen::VectorXd predicted = -(stiffness_matrix(net, o).selfadjointView<Eigen::Upper>() * u);
  return (kernel_increments(st, net, p, u) - predicted).norm() / predicted.norm();
}

// Disks of random diameters near a lattice, overlapping their neighbours by 1e-3 to 3e-3: a
// disordered network whose contacts stay closed under displacements of 1e-5.
SystemState disordered_network(const ContactParams& p) {
  SystemState lattice = triangular_lattice(8, 8, 1.0, p);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-2e-4, 2e-4);
  for (int k = 0; k < lattice.particles.size(); ++k) {
    lattice.particles.sx[k] += jitter(rng) / lattice.cell.length[0];
    lattice.particles.sy[k] += jitter(rng) / lattice.cell.length[1];
    lattice.particles.diameter[k] = 1.0 + 4e-3 + 2 * jitter(rng);
  }
  SystemState st = disks_in_contact(lattice.particles.sx, lattice.particles.sy, lattice.particles.diameter,
                                    lattice.cell.length[0], lattice.cell.length[1], p);
  for (int q = 0; q < st.contacts.size(); ++q) {  // some history, inside the Coulomb bound
    st.contacts.tangential_force[q] = 0.2 * p.mu * st.contacts.normal_force[q] * std::sin(q);
    st.contacts.rolling_moment[q] = 0.2 * p.mu_r * st.contacts.normal_force[q] * std::cos(q);
  }
  return st;
}

TEST(Moduli, FiniteDifferencesOfTheContactKernelShrinkLinearly) {
  const ContactParams p = cohesionless_params(0.8, 0.01);
  const SystemState st = disordered_network(p);
  const double coarse = mismatch(st, p, 1e-5, 3), fine = mismatch(st, p, 1e-6, 3);
  EXPECT_LT(coarse, 1e-4);
  EXPECT_LT(fine, 0.2 * coarse);  // linear in the amplitude: the neglected terms are second order
  EXPECT_GT(fine, 0.05 * coarse);
}

// An equilibrated cohesionless packing (a short run of the engine), shared by the tests below.
class EquilibratedPacking : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto dir = std::filesystem::temp_directory_path() / ("cohdem_moduli_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    Scene s = test::scene_of(
        "[material]\nF0 = 0\nmu_R = 0.005\ntangential_damping = 0.3\nrolling_damping = 0.3\n"
        "[numerics]\ndt_fraction = 0.1\nlocal_damping = 0.3\n[sample]\nN = 200\nmc_sweeps = 20\n"
        "[program]\nP_over_KN = 1e-4\nP_over_KN_max = 1e-4\nmoduli = true\n[output]\nprogress_seconds = 1e9\nrender = "
        "true\nrender_width = 200\n");
    s.output.directory = dir.string();
    const SampleId id{SampleType::cohesionless, 1};
    SampleCallbacks wired;
    wired.observers = scene_observers(s);  // as `cohdem run` wires them: moduli and pictures
    const SampleOutcome out = run_sample(s, id, wired);
    ASSERT_TRUE(out.complete) << out.message;
    const std::string path = sample_file(s, id);
    const int last = RunFile::state_count(path) - 1;
    record_ = new StateRecord(RunFile::read_state(path, last));
    // The program computed the moduli of its equilibrium state and stored them with it.
    EXPECT_FALSE(RunFile::has_moduli(path, 0));  // the fluid
    ASSERT_TRUE(RunFile::has_moduli(path, last));
    stored_ = new ModuliResult(RunFile::read_moduli(path, last));
    // [output] render: a picture of every saved state beside the run file.
    EXPECT_TRUE(std::filesystem::exists(path.substr(0, path.size() - 3) + "_00000.png"));
    EXPECT_TRUE(std::filesystem::exists(numbered_picture(path, last)));
    params_ = new ContactParams(s.contact_params());
    scene_ = new Scene(s);
    std::filesystem::remove_all(dir);
  }
  static void TearDownTestSuite() {
    delete record_;
    delete params_;
    delete stored_;
    delete scene_;
  }
  static StateRecord* record_;
  static ContactParams* params_;
  static ModuliResult* stored_;
  static Scene* scene_;
};
StateRecord* EquilibratedPacking::record_ = nullptr;
ContactParams* EquilibratedPacking::params_ = nullptr;
ModuliResult* EquilibratedPacking::stored_ = nullptr;
Scene* EquilibratedPacking::scene_ = nullptr;

TEST_F(EquilibratedPacking, ReussBelowTheModulusBelowVoigt) {
  ASSERT_TRUE(record_->equilibrated);
  // The scene's zero-force tolerance, as the program used it.
  const ElasticNetwork net = elastic_network(record_->state, *params_, scene_->zero_force(record_->state.pressure));
  const ModuliResult r = compute_moduli(net, {});
  ASSERT_TRUE(r.stable) << r.failed_dof;
  EXPECT_GT(r.rattlers, 0);  // a random packing has some
  EXPECT_LE(r.bulk_reuss, r.bulk);
  EXPECT_LE(r.bulk, r.bulk_voigt);
  EXPECT_GT(r.shear, 0.0);
  // The bond energies add up to the work of the pressure increment: 1/2 U^T F.
  double energy = 0;
  for (double e : r.energy) energy += e;
  EXPECT_NEAR(energy, 0.5 * net.area * (r.compliance[0][0] + 2 * r.compliance[0][1] + r.compliance[1][1]),
              1e-9 * energy);
  EXPECT_GT(r.energy_fraction_95, 0.0);
  EXPECT_LT(r.energy_fraction_95, 0.95);
  // The program's stored moduli are these (same state, same zero-force tolerance).
  ASSERT_NE(stored_, nullptr);
  EXPECT_EQ(stored_->bulk, r.bulk);
  EXPECT_EQ(stored_->rattlers, r.rattlers);
  EXPECT_EQ(stored_->dfn, r.dfn);
}

TEST_F(EquilibratedPacking, FiniteDifferencesMatchBelowEveryBreakpoint) {
  // Displacements below the smallest overlap: no contact opens, the law stays linear, and what
  // remains is rounding (the forces are K_N h, the increments 1e-9 of the weakest of them).
  const ElasticNetwork net = elastic_network(record_->state, *params_, 1e-12);
  double smallest = 1.0;
  for (const Bond& b : net.bonds) smallest = std::min(smallest, b.f_ne / params_->k_n);
  ASSERT_GT(smallest, 0.0);
  EXPECT_LT(mismatch(record_->state, *params_, 0.1 * smallest, 5), 1e-6);
}

}  // namespace
}  // namespace cohdem
