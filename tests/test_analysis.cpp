// Measurements on states (SPEC section 7): the scattering function against Parseval, Bragg
// peaks and the disk form factor; the mesh solid fraction; coordination, rattlers, x22 and
// contact changes on hand-built states; pores; the consolidation-curve fit on synthetic data.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "host/consolidation_fit.hpp"
#include "host/density_field.hpp"
#include "host/random_sample.hpp"
#include "host/state_analysis.hpp"
#include "kernels/contact_law.hpp"
#include "state_builder.hpp"

namespace cohdem {
namespace {

SystemState disks_at(double l, const std::vector<std::array<double, 3>>& disks) {
  return test::disks_in_cell(l, disks, false);
}

using test::add_pair;

SystemState random_disks() {
  GrainsSpec g;
  return random_sample(g, 200, 0.5, 3);
}

double true_phi(const SystemState& st) {
  double a = 0;
  for (double d : st.particles.diameter) a += M_PI * d * d / 4;
  return a / (st.cell.length[0] * st.cell.length[1]);
}

TEST(Density, MeshSolidFractionMatchesTheDisks) {
  const SystemState st = random_disks();
  const Mesh m = indicator_mesh(st, MeshSettings{});
  EXPECT_NEAR(m.mean(), true_phi(st), 2e-3);
}

TEST(Density, ParsevalOnTheMesh) {
  const Mesh m = indicator_mesh(random_disks(), MeshSettings{});
  double sum = 0;
  for (double c : m.coverage) sum += c * c * m.hx * m.hy;
  EXPECT_NEAR(scattering_function(m).sum_all_modes / sum, 1.0, 1e-10);
}

TEST(Density, TriangularLatticeHasItsBraggPeak) {
  std::vector<std::array<double, 3>> disks;
  const int n = 16;
  const double spacing = 1.0, row = spacing * std::sqrt(3.0) / 2;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) disks.push_back({{(i + 0.5 * (j % 2)) * spacing, j * row, 0.9}});
  SystemState st = disks_at(n * spacing, disks);
  st.cell.length[1] = n * row;
  for (int k = 0; k < st.particles.size(); ++k) st.particles.sy[k] = disks[k][1] / st.cell.length[1];
  const ScatteringFunction s = scattering_function(indicator_mesh(st, MeshSettings{}));
  std::size_t peak = 0;
  for (std::size_t b = 0; b < s.k.size(); ++b)
    if (s.intensity[b] > s.intensity[peak]) peak = b;
  const double expected = 4 * M_PI / (std::sqrt(3.0) * spacing);  // first shell of the reciprocal lattice
  EXPECT_NEAR(s.k[peak], expected, 2 * M_PI / st.cell.length[0]);
}

TEST(Density, ASingleDiskHasItsFormFactor) {
  const double radius = 0.5, l = 16;
  const SystemState st = disks_at(l, {{{8.0, 8.0, 2 * radius}}});
  MeshSettings fine;
  fine.cells_per_a = 32;
  const ScatteringFunction s = scattering_function(indicator_mesh(st, fine));
  int checked = 0;
  for (std::size_t b = 0; b < s.k.size(); ++b) {
    const double kr = s.k[b] * radius;
    if (kr > 3.0) break;
    const double amplitude = 2 * M_PI * radius * radius * std::cyl_bessel_j(1.0, kr) / kr;
    EXPECT_NEAR(s.intensity[b] / (amplitude * amplitude / (l * l)), 1.0, 0.02) << "k = " << s.k[b];
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

// A power law generated exactly: the fit returns its exponent.
TEST(Density, PowerLawFitReturnsTheExponent) {
  ScatteringFunction s;
  for (int b = 1; b <= 40; ++b) {
    const double k = 0.1 * b;
    s.k.push_back(k);
    s.intensity.push_back(k < 0.5 ? 5.0 * std::pow(0.5, -1.7) : 5.0 * std::pow(k, -1.7));
  }
  const PowerLawFit f = fit_power_law(s, 1.0);
  EXPECT_NEAR(f.d_f, 1.7, 1e-9);
  EXPECT_NEAR(f.xi, 2 * M_PI / 0.5, 1e-6);
}

Mesh covered_mesh(int n, double h) {
  Mesh m;
  m.nx = m.ny = n;
  m.hx = m.hy = h;
  m.coverage.assign(std::size_t(n) * n, 1.0);
  return m;
}

void carve_hole(Mesh& m, double cx, double cy, double radius) {
  for (int y = 0; y < m.ny; ++y) {
    for (int x = 0; x < m.nx; ++x) {
      const double lx = m.nx * m.hx, ly = m.ny * m.hy;
      double dx = (x + 0.5) * m.hx - cx, dy = (y + 0.5) * m.hy - cy;
      dx -= lx * std::round(dx / lx);
      dy -= ly * std::round(dy / ly);
      if (dx * dx + dy * dy < radius * radius) m.coverage[std::size_t(y) * m.nx + x] = 0.0;
    }
  }
}

TEST(Pores, OneHoleHasTheRadiusOfGyrationOfADisk) {
  for (const double centre : {8.0, 0.0}) {  // in the middle, then across the periodic corner
    Mesh m = covered_mesh(64, 0.25);
    carve_hole(m, centre, centre, 3.0);
    const Pores p = find_pores(m);
    ASSERT_EQ(p.count, 1);
    EXPECT_EQ(p.percolating, 0);
    EXPECT_NEAR(p.xi_prime, 3.0 / std::sqrt(2.0), 0.02) << "centre " << centre;
  }
  Mesh band = covered_mesh(32, 0.25);
  for (int x = 0; x < 32; ++x) band.coverage[5 * 32 + x] = 0.0;  // a channel around the cell
  const Pores p = find_pores(band);
  EXPECT_EQ(p.count, 1);
  EXPECT_EQ(p.percolating, 1);
  EXPECT_TRUE(std::isnan(p.xi_prime));
}

TEST(Structure, CoordinationRattlersAndX22OnAHandBuiltState) {
  // A triangle 0-1-2 with a tail 2-3, plus a distant pair 0-4 and a zero-force contact 1-4.
  SystemState st = disks_at(10, {{{1, 1, 1}}, {{2, 1, 1}}, {{1.5, 1.8, 1}}, {{1.5, 2.8, 1}}, {{3, 3, 1}}});
  add_pair(st, 0, 1, 1.0);
  add_pair(st, 0, 2, 2.0);
  add_pair(st, 0, 4, -0.5, kDistant);
  add_pair(st, 1, 2, 1.5);
  add_pair(st, 1, 4, 0.0);
  add_pair(st, 2, 3, 0.7);
  st.pressure = 1.0;
  AnalysisSettings s;
  s.zero_force = 1e-9;
  s.f0 = 0;  // cohesionless: rattlers searched
  const StateAnalysis a = analyze_state(st, nullptr, s);
  EXPECT_DOUBLE_EQ(a.summary.z, 2.0 * 6 / 5);
  EXPECT_DOUBLE_EQ(a.summary.z_plus, 2.0 * 4 / 5);
  EXPECT_DOUBLE_EQ(a.summary.z_minus, 2.0 * 1 / 5);
  EXPECT_DOUBLE_EQ(a.summary.z_zero, 2.0 * 1 / 5);
  EXPECT_EQ(a.summary.distant, 1);
  // Coordinations 0:3 1:3 2:3 3:1 4:2: no pair joins two 2-coordinated disks.
  EXPECT_DOUBLE_EQ(a.x22, 0.0);
  // 3 has one force-carrying pair, 4 one too (the distant pair; 1-4 carries none): both rattle.
  EXPECT_EQ(a.rattlers, 2);
  EXPECT_DOUBLE_EQ(a.x0, 0.4);
  EXPECT_DOUBLE_EQ(a.z_star, a.summary.z / 0.6);
  EXPECT_EQ(a.changes.maintained, -1);

  // A chain of four carries no force on its ends: removed one after the other, all rattle.
  SystemState chain = disks_at(10, {{{1, 1, 1}}, {{2, 1, 1}}, {{3, 1, 1}}, {{4, 1, 1}}});
  for (int k = 0; k < 3; ++k) add_pair(chain, k, k + 1, 1.0);
  EXPECT_EQ(analyze_state(chain, nullptr, s).rattlers, 4);
  // A ring of four: every pair joins two disks of coordination 2.
  SystemState ring = disks_at(10, {{{1, 1, 1}}, {{2, 1, 1}}, {{2, 2, 1}}, {{1, 2, 1}}});
  for (int k = 0; k < 3; ++k) add_pair(ring, k, k + 1, 1.0);
  add_pair(ring, 0, 3, 1.0);
  EXPECT_DOUBLE_EQ(analyze_state(ring, nullptr, s).x22, 1.0);
}

TEST(Structure, ContactChangesBetweenTwoStates) {
  SystemState before = disks_at(10, {{{1, 1, 1}}, {{2, 1, 1}}, {{3, 1, 1}}, {{4, 1, 1}}});
  SystemState after = before;
  add_pair(before, 0, 1, 1.0);  // sorted by (i, j), as the engine stores them
  add_pair(before, 0, 3, -0.1, kDistant);  // distant pairs are not contacts
  add_pair(before, 1, 2, 1.0);
  add_pair(before, 2, 3, 1.0);
  add_pair(after, 0, 1, 1.0);
  add_pair(after, 0, 3, 1.0);
  add_pair(after, 1, 2, -0.2, kDistant);
  add_pair(after, 2, 3, 1.0);
  const ContactChanges c = contact_changes(before.contacts, after.contacts);
  EXPECT_EQ(c.maintained, 2);
  EXPECT_EQ(c.destroyed, 1);
  EXPECT_EQ(c.created, 1);
}

TEST(Structure, ForceHistogramIsANormalizedDensity) {
  // Seven bins of width 0.2 from 0.1 to 1.5: three values in the first, one in the fourth, the
  // largest in the last (its upper edge belongs to it); density = count / (5 x 0.2).
  const Histogram h = histogram({0.1, 0.2, 0.2, 0.8, 1.5}, 7);
  ASSERT_EQ(h.density.size(), 7u);
  const double expected[7] = {3.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0};
  double integral = 0;
  for (std::size_t b = 0; b < h.density.size(); ++b) {
    EXPECT_NEAR(h.density[b], expected[b], 1e-12) << "bin " << b;
    integral += h.density[b] * (h.edges[b + 1] - h.edges[b]);
  }
  EXPECT_NEAR(integral, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(h.edges.front(), 0.1);
  EXPECT_DOUBLE_EQ(h.edges.back(), 1.5);
}

TEST(ConsolidationFit, RecoversKnownParametersFromNoisyData) {
  const double lambda = 0.1, phi_m = 0.8, alpha = 0.6, p0 = 0.05, phi0 = 0.55;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 1e-4);
  std::vector<double> x, phi;
  for (int k = -8; k <= 30; ++k) {
    const double p = p0 * std::pow(10.0, k / 8.0);
    // Regime I below P0: a much flatter line that joins the curve at P0.
    const double inv = p < p0 ? 1 / phi0 - 0.2 * lambda * std::log(p / p0)
                              : consolidation_curve(p, lambda, phi_m, alpha, p0, phi0);
    x.push_back(p);
    phi.push_back(1 / (inv + noise(rng)));
  }
  const ConsolidationFit f = fit_consolidation(x, phi);
  ASSERT_TRUE(f.converged);
  EXPECT_NEAR(f.p0, p0, 1e-12);
  EXPECT_EQ(f.points, 31);
  EXPECT_NEAR(f.lambda, lambda, std::max(5 * f.lambda_error, 0.002));
  EXPECT_NEAR(f.phi_m, phi_m, std::max(5 * f.phi_m_error, 0.002));
  EXPECT_NEAR(f.alpha, alpha, std::max(5 * f.alpha_error, 0.02));
  EXPECT_LT(f.rms, 3e-4);
  EXPECT_LT(f.lambda_error, 0.01);
}

}  // namespace
}  // namespace cohdem
