#pragma once
// The two-regime consolidation model behind the fits of consolidation_fit.hpp, fitted at each P0
// of a grid (the profile over P0) and averaged over P0 (docs/NUMERICS.md, "Consolidation fit").
// Below P0 (regime I) a straight line in ln x of slope s, 0 <= s <= 0.7 lambda, joins the formula
// at P0 continuously; from P0 on, the formula. One curve or several: the curves share lambda,
// Phi_M, alpha and P0, each has its own Phi0 and s.
#include <vector>

namespace cohdem::consolidation {

// One compression branch: x = P* increasing and Phi there. `weight` multiplies its squared
// residuals: a run drawn k times into a bootstrap replicate counts k times.
struct Curve {
  std::vector<double> x, phi;
  double weight = 1;
};

// The least-squares fit at one P0. The residuals are in Phi, not 1/Phi: the scatter from sample
// to sample is about the same in Phi at every pressure, so they weigh the states evenly.
struct ProfilePoint {
  double log_p0 = 0;
  double lambda = 0, inverse_phi_m = 0, log_alpha = 0;
  std::vector<double> inverse_phi0, slope_fraction;  // per curve; s = lambda slope_fraction
  double cost = 0;                                   // weighted sum of squared residuals
  bool converged = false;
};

// The average over P0, each grid point weighted by its likelihood exp(-(cost - min)/(2 s^2)),
// s^2 the residual variance of the best one: it moves continuously with the data, where the
// best grid point alone jumps between neighbouring states.
struct Average {
  double log_p0 = 0;
  // The likelihood's own spread of ln P0 (its standard deviation). Where a single state lies
  // below the junction, every P0 between it and the next fits as well: the data cannot place P0
  // closer, however often the noise is redrawn, so the errors of P0 are never smaller than this.
  double log_p0_spread = 0;
  double lambda = 0, phi_m = 0, alpha = 0;
  std::vector<double> phi0, slope;  // per curve, Phi0 on the averaged curve at the averaged P0
  bool converged = false;           // every grid point of weight > 1e-3 converged
};

// 1/Phi of the two-regime model.
double two_regime_curve(double x, double p0, double lambda, double phi_m, double alpha, double phi0, double slope);

// ln P0 from the lowest x of all curves up to the highest that leaves kConsolidationMinimumPoints
// states of every curve at x >= P0, three grid points per mean step of ln x (empty: a curve too short).
std::vector<double> p0_grid(const std::vector<Curve>& curves);

// The fit at every grid point, and at points added between them where the likelihood is high.
std::vector<ProfilePoint> fit_profile(const std::vector<Curve>& curves, const std::vector<double>& grid);

// The fit at each `relevant` point of a profile on the same grid (the curves as `start`'s),
// started from `start`'s fit there: a bootstrap replicate. The others get an infinite cost.
std::vector<ProfilePoint> refit_profile(const std::vector<Curve>& curves, const std::vector<ProfilePoint>& start,
                                        const std::vector<bool>& relevant);

// The points whose weight in the average is not negligible (exp(-50) of the largest).
std::vector<bool> relevant_points(const std::vector<Curve>& curves, const std::vector<ProfilePoint>& profile);

Average average_over_p0(const std::vector<Curve>& curves, const std::vector<ProfilePoint>& profile);

// The averaged model's Phi at the states of curve `c`: the likelihood-weighted mean of every
// grid point's fit (the bootstrap's fitted values).
std::vector<double> averaged_prediction(const std::vector<Curve>& curves, const std::vector<ProfilePoint>& profile,
                                        int c);

}  // namespace cohdem::consolidation
