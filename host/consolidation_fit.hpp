#pragma once
// Fit of SPEC section 7's consolidation curve (regimes II and III), with x = P*:
//   1/Phi = 1/Phi0 - lambda ln{ (x/P0) [1 - exp(-(P1/x)^alpha)]^(1/alpha) },
//   lambda ln(P1/P0) = 1/Phi0 - 1/Phi_M,
// for x >= P0, where P0 is where the curve joins the straight line in the (ln P*, 1/Phi) plane.
#include <cmath>
#include <vector>

namespace cohdem {

// The fewest compression states a fit is made from.
constexpr int kConsolidationMinimumPoints = 8;

struct ConsolidationFit {
  bool converged = false;  // Levenberg-Marquardt stopped on its own, not at its iteration cap
  double lambda = NAN, lambda_error = NAN;
  double phi_m = NAN, phi_m_error = NAN;
  double alpha = NAN, alpha_error = NAN;
  double p0 = NAN, phi0 = NAN, p1 = NAN;
  int points = 0;      // states with x >= P0 in the fit
  double rms = NAN;    // root-mean-square residual in 1/Phi
};

// 1/Phi of the formula.
double consolidation_curve(double x, double lambda, double phi_m, double alpha, double p0, double phi0);

// P0: the first state from which the slope -d(1/Phi)/d(ln x), taken over three steps (single
// steps are too noisy), first reaches 70% of its largest value, then the earliest state of that
// window whose fit's rms residual is within 1.5 times the window's best: where regime I's gentle slope joins regime II's straight line. Phi0 is the
// data's Phi there; at least kConsolidationMinimumPoints states are fitted (none: an empty fit).
// Pressures > 0 and increasing (a compression branch).
ConsolidationFit fit_consolidation(const std::vector<double>& pressure, const std::vector<double>& phi);

}  // namespace cohdem
