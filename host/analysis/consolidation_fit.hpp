#pragma once
// Fit of MODEL.md section 7's consolidation curve (regimes II and III), with x = P*:
//   1/Phi = 1/Phi0 - lambda ln{ (x/P0) [1 - exp(-(P1/x)^alpha)]^(1/alpha) },
//   lambda ln(P1/P0) = 1/Phi0 - 1/Phi_M,
// for x >= P0, where P0 is where the curve joins the straight line in the (ln P*, 1/Phi) plane.
// P0 is not one of the states: below it a straight line in ln x (regime I) joins the formula
// continuously, and the fit is averaged over P0 weighted by its likelihood, so that it moves
// continuously with the data (consolidation_profile.hpp, docs/NUMERICS.md). The errors come from
// a bootstrap that redoes the whole fit, P0 included, in every replicate.
#include <cmath>
#include <cstdint>
#include <vector>

namespace cohdem {

// The fewest compression states a fit is made from, all at x >= P0.
constexpr int kConsolidationMinimumPoints = 8;

struct BootstrapOptions {
  int replicates = 200;     // 0: no errors
  std::uint64_t seed = 14;  // fixed: the same data give the same errors
};

struct ConsolidationFit {
  bool converged = false;  // every fit that weighs in the average over P0 stopped before its cap
  double lambda = NAN, lambda_error = NAN;
  double phi_m = NAN, phi_m_error = NAN;
  double alpha = NAN, alpha_error = NAN;
  double p0 = NAN, p0_error = NAN;
  double phi0 = NAN, phi0_error = NAN;  // of the fitted curve at P0, not a state's
  double p1 = NAN;
  double regime_i_slope = NAN;  // -d(1/Phi)/d(ln x) of the line below P0
  int points = 0;               // states with x >= P0
  double rms = NAN;             // root-mean-square residual in 1/Phi of those states
  int replicates = 0;           // bootstrap replicates behind the errors (0: none)
};

// One compression branch: reduced pressures > 0, increasing, and the solid fractions there.
struct CompressionCurve {
  std::vector<double> pressure, phi;
};

// A campaign's curves fitted together: lambda, Phi_M, alpha and P0 shared, Phi0 and the regime-I
// slope each curve's own. Errors from a bootstrap over the curves (the samples).
struct JointConsolidationFit {
  bool converged = false;
  int runs = 0;  // curves in the fit: those with at least kConsolidationMinimumPoints states
  double lambda = NAN, lambda_error = NAN;
  double phi_m = NAN, phi_m_error = NAN;
  double alpha = NAN, alpha_error = NAN;
  double p0 = NAN, p0_error = NAN;
  double rms = NAN;    // in 1/Phi, of every curve's states at x >= P0
  int replicates = 0;  // 0: no errors (fewer than two curves, or none asked for)
};

// 1/Phi of the formula.
double consolidation_curve(double x, double lambda, double phi_m, double alpha, double p0, double phi0);

// An empty fit (points = 0) for fewer than kConsolidationMinimumPoints states, or when no fit is
// finite (a NaN among the data). The errors: a residual bootstrap (the fitted values plus the
// residuals drawn with replacement), half the width of the central 68% of the replicates.
ConsolidationFit fit_consolidation(const std::vector<double>& pressure, const std::vector<double>& phi,
                                   const BootstrapOptions& bootstrap = {});

// Curves with fewer than kConsolidationMinimumPoints states are left out; none left: an empty
// fit (runs = 0). The errors: the curves drawn with replacement, the spread scaled by
// sqrt(R / (R - 1)) so that for a mean it would be the usual standard error.
JointConsolidationFit fit_consolidation_jointly(const std::vector<CompressionCurve>& curves,
                                                const BootstrapOptions& bootstrap = {});

}  // namespace cohdem
