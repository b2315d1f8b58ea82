// Measurements on states (MODEL.md section 7): the scattering function against Parseval, Bragg
// peaks and the disk form factor; the mesh solid fraction; coordination, rattlers, x22 and
// contact changes on hand-built states; pores; the consolidation-curve fit on synthetic data, its
// errors and its storage.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "host/analysis/analysis_file.hpp"
#include "host/analysis/consolidation_fit.hpp"
#include "host/analysis/consolidation_profile.hpp"
#include "host/analysis/density_field.hpp"
#include "host/analysis/state_analysis.hpp"
#include "host/io/run_file.hpp"
#include "host/io/run_file_hdf5.hpp"
#include "host/protocol/random_sample.hpp"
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

// Three disks in a row along x (contacts at 0 degrees) and a pair at 45 degrees, with known
// forces: the fabric and the anisotropies of the Fourier forms (host/state/fabric.hpp).
TEST(Structure, FabricOfHandBuiltContacts) {
  const double c = std::sqrt(0.5) * 0.99;
  SystemState st = disks_at(20.0, {{2, 2, 1}, {2.99, 2, 1}, {3.98, 2, 1}, {10, 10, 1}, {10 + c, 10 + c, 1}});
  add_pair(st, 0, 1, 2.0);
  add_pair(st, 1, 2, 2.0);
  add_pair(st, 3, 4, 2.0);
  st.contacts.tangential_force[2] = 0.5;
  const Fabric f = fabric_of(st);
  EXPECT_EQ(f.contacts, 3);
  // <n n> over n = (1, 0), (1, 0), (1, 1)/sqrt 2.
  EXPECT_NEAR(f.f11, (2 + 0.5) / 3, 1e-12);
  EXPECT_NEAR(f.f22, 0.5 / 3, 1e-12);
  EXPECT_NEAR(f.f12, 0.5 / 3, 1e-12);
  EXPECT_NEAR(f.a_c, 2 * std::hypot(f.f11 - f.f22, 2 * f.f12), 1e-12);
  EXPECT_NEAR(f.theta_c, 0.5 * std::atan2(2 * f.f12, f.f11 - f.f22), 1e-12);
  // Equal normal forces: their tensor is the fabric's, no anisotropy of their own.
  EXPECT_NEAR(f.a_n, 0.0, 1e-12);
  // One tangential force 0.5 at 45 degrees, over <F_N> = 2 and 3 contacts: t n symmetrized there
  // is [[-1/2, 0], [0, 1/2]], so the deviator is 0.5 / 6 times it and a_t = 2 * 0.5 / 6.
  EXPECT_NEAR(f.a_t, 2 * 0.5 / 6, 1e-12);
  // Distant pairs are not contacts.
  add_pair(st, 0, 3, -1.0, kDistant);
  EXPECT_EQ(fabric_of(st).contacts, 3);
}

TEST(Structure, ContactChangesBetweenTwoStates) {
  SystemState before = disks_at(10, {{{1, 1, 1}}, {{2, 1, 1}}, {{3, 1, 1}}, {{4, 1, 1}}});
  SystemState after = before;
  add_pair(before, 0, 1, 1.0);             // sorted by (i, j), as the engine stores them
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

// The consolidation-curve fit on synthetic compression branches: the default scene's states
// (P* = 0.01 10^(k/8) up to 13.3), Phi from the formula above P0 and from a gentler straight line
// in ln P* below it, plus normal noise in Phi.
struct KnownCurve {
  double lambda = 0.18, phi_m = 0.80, alpha = 0.6, p0 = 0.0205, phi0 = 0.47, slope = 0.06;

  double inverse_phi(double x) const {
    return x >= p0 ? consolidation_curve(x, lambda, phi_m, alpha, p0, phi0)
                   : consolidation_curve(p0, lambda, phi_m, alpha, p0, phi0) - slope * std::log(x / p0);
  }
};

CompressionCurve noisy_curve(const KnownCurve& known, double sigma, std::mt19937_64& rng, int states = 26) {
  std::normal_distribution<double> noise(0.0, sigma);
  CompressionCurve c;
  for (int k = 0; k < states; ++k) {
    c.pressure.push_back(0.01 * std::pow(10.0, k / 8.0));
    c.phi.push_back(1 / known.inverse_phi(c.pressure.back()) + noise(rng));
  }
  return c;
}

TEST(ConsolidationFit, TwoRegimeCurveIsTheFormulaFromP0AndALineBelow) {
  const KnownCurve k;
  for (double x : {0.0205, 0.03, 0.5, 13.0})
    EXPECT_NEAR(consolidation::two_regime_curve(x, k.p0, k.lambda, k.phi_m, k.alpha, k.phi0, k.slope),
                consolidation_curve(x, k.lambda, k.phi_m, k.alpha, k.p0, k.phi0), 1e-12);
  const double at_p0 = consolidation_curve(k.p0, k.lambda, k.phi_m, k.alpha, k.p0, k.phi0);
  EXPECT_NEAR(consolidation::two_regime_curve(k.p0 * (1 - 1e-9), k.p0, k.lambda, k.phi_m, k.alpha, k.phi0, k.slope),
              at_p0, 1e-9);
  EXPECT_NEAR(consolidation::two_regime_curve(k.p0 / 2, k.p0, k.lambda, k.phi_m, k.alpha, k.phi0, k.slope),
              at_p0 + k.slope * std::log(2.0), 1e-12);
}

TEST(ConsolidationFit, RecoversKnownParametersWithinItsErrors) {
  const KnownCurve k;
  std::mt19937_64 rng(11);
  const CompressionCurve c = noisy_curve(k, 5e-4, rng);
  const ConsolidationFit f = fit_consolidation(c.pressure, c.phi, {100});
  ASSERT_TRUE(f.converged);
  EXPECT_EQ(f.replicates, 100);
  // Three stated errors: a miss has odds of about 1 in 400 per parameter for honest errors.
  EXPECT_NEAR(f.lambda, k.lambda, 3 * f.lambda_error);
  EXPECT_NEAR(f.phi_m, k.phi_m, 3 * f.phi_m_error);
  EXPECT_NEAR(f.alpha, k.alpha, 3 * f.alpha_error);
  EXPECT_NEAR(f.p0, k.p0, 3 * f.p0_error);
  EXPECT_NEAR(f.phi0, k.phi0, 3 * f.phi0_error);
  // Informative, not merely wide: noise 5e-4 in Phi pins lambda to a few 1e-3.
  EXPECT_LT(f.lambda_error, 0.005);
  EXPECT_LT(f.p0_error, 0.3 * k.p0);
  EXPECT_NEAR(f.regime_i_slope, k.slope, 0.03);
  EXPECT_EQ(f.points, 26 - 3);  // P0 between the third state and the fourth
  EXPECT_NEAR(f.p1, k.p0 * std::exp((1 / k.phi0 - 1 / k.phi_m) / k.lambda), 0.3 * f.p1);
  EXPECT_LT(f.rms, 3e-3);  // 5e-4 in Phi is 2e-3 in 1/Phi at Phi = 0.5
}

// The flip case: a regime-I slope two thirds of lambda, P0 between two states. The former rule
// (the first window of three steps whose slope reached 70% of the steepest) put P0 on different
// states for different noise draws: on this curve, with 40 draws of 1e-3, at 0.0133, 0.0178 and
// 0.0237, 11 of 20 pairs of draws apart and 15 of 20 with lambdas further apart than twice their
// combined stated errors.
TEST(ConsolidationFit, NearIdenticalCurvesGiveTheSameFit) {
  KnownCurve k;
  k.slope = 0.12;
  int beyond = 0, comparisons = 0;
  for (double sigma : {1e-4, 1e-3}) {
    std::mt19937_64 rng(sigma < 5e-4 ? 3 : 4);
    for (int pair = 0; pair < 4; ++pair) {
      const CompressionCurve a = noisy_curve(k, sigma, rng), b = noisy_curve(k, sigma, rng);
      const ConsolidationFit fa = fit_consolidation(a.pressure, a.phi, {50}),
                             fb = fit_consolidation(b.pressure, b.phi, {50});
      ASSERT_GT(fa.points, 0);
      ASSERT_GT(fb.points, 0);
      beyond += std::abs(fa.lambda - fb.lambda) > 2 * std::hypot(fa.lambda_error, fb.lambda_error);
      beyond += std::abs(fa.p0 - fb.p0) > 2 * std::hypot(fa.p0_error, fb.p0_error);
      comparisons += 2;
      // Nearly the same fit. At 1e-3 the fits scatter by 0.0018 in lambda and 0.11 in ln P0 (40
      // draws), so a pair differs by 0.0025 and 0.15 (one standard deviation): 5% of lambda and
      // two state steps (0.58 in ln P*) are over three of those. The former rule's flip in the
      // default scene was four steps, from 0.024 to 0.075, and lambda doubled.
      EXPECT_LT(std::abs(fa.lambda - fb.lambda), 0.05 * k.lambda) << "sigma " << sigma << ", pair " << pair;
      EXPECT_LT(std::abs(std::log(fa.p0 / fb.p0)), 2 * std::log(10.0) / 8) << "sigma " << sigma << ", pair " << pair;
    }
  }
  // Honest errors put 4.6% of the differences beyond two combined errors: of 16, 3 or more
  // with odds of 1 in 30.
  EXPECT_LE(beyond, 2) << "of " << comparisons;
}

// 20 campaigns of 5 samples, each with its own Phi0 and regime-I slope and noise 1e-3 in Phi.
// With five samples the bootstrap error is itself a five-sample estimate, so the truth lies
// within two of them about as often as |t| < 2 for Student's t with 4 degrees of freedom: 88%.
// At 88%, 13 or fewer of 20 has odds of 1 in 100.
TEST(ConsolidationFit, JointFitErrorsCoverTheTruth) {
  const KnownCurve k;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  constexpr int kCampaigns = 20;
  int covered[4] = {0, 0, 0, 0};
  double squared_miss[4] = {0, 0, 0, 0}, stated[4] = {0, 0, 0, 0};
  for (int c = 0; c < kCampaigns; ++c) {
    std::vector<CompressionCurve> samples;
    for (int s = 0; s < 5; ++s) {
      KnownCurve sample = k;
      sample.phi0 += 0.005 * gauss(rng);
      sample.slope *= 1 + 0.3 * gauss(rng);
      samples.push_back(noisy_curve(sample, 1e-3, rng));
    }
    const JointConsolidationFit f = fit_consolidation_jointly(samples, {50});
    ASSERT_EQ(f.runs, 5);
    ASSERT_EQ(f.replicates, 50);
    const double miss[4] = {f.lambda - k.lambda, f.phi_m - k.phi_m, f.alpha - k.alpha, f.p0 - k.p0};
    const double error[4] = {f.lambda_error, f.phi_m_error, f.alpha_error, f.p0_error};
    for (int q = 0; q < 4; ++q) {
      covered[q] += std::abs(miss[q]) <= 2 * error[q];
      squared_miss[q] += miss[q] * miss[q] / kCampaigns;
      stated[q] += error[q] / kCampaigns;
    }
  }
  const char* names[4] = {"lambda", "Phi_M", "alpha", "P0"};
  for (int q = 0; q < 4; ++q) {
    EXPECT_GE(covered[q], 14) << names[q];
    // Neither too small nor needlessly wide: the rms miss against the mean stated error.
    const double ratio = std::sqrt(squared_miss[q]) / stated[q];
    EXPECT_GT(ratio, 0.5) << names[q];
    EXPECT_LT(ratio, 2.0) << names[q];
  }
}

TEST(ConsolidationFit, TooFewStatesGiveAnEmptyFit) {
  const KnownCurve k;
  std::mt19937_64 rng(5);
  const CompressionCurve short_curve = noisy_curve(k, 1e-3, rng, kConsolidationMinimumPoints - 1);
  const ConsolidationFit f = fit_consolidation(short_curve.pressure, short_curve.phi);
  EXPECT_EQ(f.points, 0);
  EXPECT_FALSE(f.converged);
  EXPECT_TRUE(std::isnan(f.lambda));
  EXPECT_EQ(fit_consolidation({}, {}).points, 0);
  EXPECT_EQ(fit_consolidation({0.1}, {0.5}).points, 0);
  CompressionCurve broken = noisy_curve(k, 1e-3, rng);
  broken.phi[10] = NAN;
  EXPECT_EQ(fit_consolidation(broken.pressure, broken.phi, {5}).points, 0);
  EXPECT_EQ(fit_consolidation_jointly({broken, broken}, {5}).runs, 0);
  EXPECT_EQ(fit_consolidation_jointly({}).runs, 0);
  EXPECT_EQ(fit_consolidation_jointly({short_curve, short_curve}).runs, 0);
  // The short curve left out; one curve left: a fit without errors.
  const JointConsolidationFit one = fit_consolidation_jointly({short_curve, noisy_curve(k, 1e-3, rng)}, {20});
  EXPECT_EQ(one.runs, 1);
  EXPECT_EQ(one.replicates, 0);
  EXPECT_NEAR(one.lambda, k.lambda, 0.02);
  EXPECT_TRUE(std::isnan(one.lambda_error));
  // Just enough states: all of them at P0 and above.
  const CompressionCurve just = noisy_curve(k, 1e-4, rng, 30);
  const std::vector<double> x(just.pressure.end() - kConsolidationMinimumPoints, just.pressure.end());
  const std::vector<double> phi(just.phi.end() - kConsolidationMinimumPoints, just.phi.end());
  const ConsolidationFit least = fit_consolidation(x, phi, {20});
  EXPECT_EQ(least.points, kConsolidationMinimumPoints);
  EXPECT_DOUBLE_EQ(least.p0, x.front());
}

TEST(ConsolidationFit, BootstrapIsDeterministic) {
  const KnownCurve k;
  std::mt19937_64 rng(9);
  const CompressionCurve c = noisy_curve(k, 1e-3, rng);
  const ConsolidationFit a = fit_consolidation(c.pressure, c.phi, {30}), b = fit_consolidation(c.pressure, c.phi, {30});
  EXPECT_EQ(a.lambda_error, b.lambda_error);
  EXPECT_EQ(a.p0_error, b.p0_error);
  const ConsolidationFit other_seed = fit_consolidation(c.pressure, c.phi, {30, 15});
  EXPECT_EQ(other_seed.lambda, a.lambda);
  EXPECT_NE(other_seed.lambda_error, a.lambda_error);
  const ConsolidationFit none = fit_consolidation(c.pressure, c.phi, {0});
  EXPECT_EQ(none.lambda, a.lambda);
  EXPECT_EQ(none.replicates, 0);
  EXPECT_TRUE(std::isnan(none.lambda_error));
}

TEST(ConsolidationFit, StoredInTheRunFile) {
  const KnownCurve k;
  std::mt19937_64 rng(13);
  const CompressionCurve c = noisy_curve(k, 1e-3, rng);
  const ConsolidationFit f = fit_consolidation(c.pressure, c.phi, {20});
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("cohdem_fit_" + std::to_string(::getpid()) + ".h5");
  std::filesystem::remove(path);
  RunFile::create(path.string(), "");
  write_run_analysis(path.string(), {}, &f, "P*");
  {
    using namespace run_file_detail;
    const Io io{path.string()};
    const Handle file = open_run(io, H5F_ACC_RDONLY);
    const Handle g = open_group(io, file, "analysis");
    EXPECT_EQ(read_attr<double>(io, g, "lambda"), f.lambda);
    EXPECT_EQ(read_attr<double>(io, g, "lambda_error"), f.lambda_error);
    EXPECT_EQ(read_attr<double>(io, g, "P0"), f.p0);
    EXPECT_EQ(read_attr<double>(io, g, "P0_error"), f.p0_error);
    EXPECT_EQ(read_attr<double>(io, g, "phi0_error"), f.phi0_error);
    EXPECT_EQ(read_attr<double>(io, g, "regime_I_slope"), f.regime_i_slope);
    EXPECT_EQ(read_attr<int>(io, g, "bootstrap_replicates"), 20);
    EXPECT_EQ(read_attr<int>(io, g, "points"), f.points);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace cohdem
