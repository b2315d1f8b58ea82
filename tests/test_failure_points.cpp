// The failure points of yield-surface probes and the modified Cam-clay fit
// (host/analysis/failure_points.hpp): brackets from a probe's records, means over samples, and an
// ellipse recovered from points on it.
#include <gtest/gtest.h>

#include <cmath>

#include "host/analysis/failure_points.hpp"

namespace cohdem {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A probe state at (p, q) of a probe from p0 in direction theta.
StateRecord probe_state(double p0, double theta, double x, bool failed) {
  StateRecord r;
  r.branch = Branch::probe;
  r.path.on_path = true;
  r.path.p0 = p0;
  r.path.theta = theta;
  r.path.x = x;
  const double p = p0 * (1 + x * std::cos(theta * kPi / 180)), q = p0 * x * std::sin(theta * kPi / 180);
  r.path.imposed[0] = p - q;
  r.path.imposed[1] = p + q;
  r.path.failed = failed;
  r.equilibrated = !failed;
  return r;
}

TEST(FailurePoints, EachDirectionIsBracketedByItsLastHeldAndItsFailedState) {
  std::vector<StateRecord> records(2);  // fluid and the consolidated state: not probe states
  records[1].branch = Branch::compression;
  for (double x : {0.1, 0.2}) records.push_back(probe_state(2.0, 90, x, false));
  records.push_back(probe_state(2.0, 90, 0.3, true));
  records.push_back(probe_state(2.0, 180, 0.1, true));  // the first state fails: bracketed by the start
  records.push_back(probe_state(2.0, 0, 0.1, false));   // never fails
  const std::vector<ProbeDirection> d = probe_directions(records, 1.0);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_TRUE(d[0].failed);
  EXPECT_NEAR(d[0].held_q, 0.4, 1e-12);
  EXPECT_NEAR(d[0].failed_q, 0.6, 1e-12);
  EXPECT_NEAR(d[0].q(), 0.5, 1e-12);
  EXPECT_NEAR(d[0].p(), 2.0, 1e-12);
  EXPECT_NEAR(d[0].bracket(), 0.1, 1e-12);
  EXPECT_NEAR(d[1].held_p, 2.0, 1e-12);
  EXPECT_NEAR(d[1].failed_p, 1.8, 1e-12);
  EXPECT_FALSE(d[2].failed);
}

TEST(FailurePoints, MeansAndStandardErrorsOverSamplesNormalisedByTheConsolidationPressure) {
  std::vector<ProbeDirection> d(3);
  for (int k = 0; k < 3; ++k) {
    d[k].consolidation = 4.0, d[k].p0 = 2.0, d[k].theta = 90;  // OCR 2
    d[k].failed = k < 2;
    d[k].held_p = d[k].failed_p = 2.0;
    d[k].held_q = 0.8 + 0.4 * k, d[k].failed_q = d[k].held_q + 0.2;
  }
  const std::vector<FailurePoint> f = failure_points(d);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].samples, 3);
  EXPECT_EQ(f[0].failed, 2);
  EXPECT_NEAR(f[0].p, 0.5, 1e-12);
  EXPECT_NEAR(f[0].q, (0.9 + 1.3) / 2 / 4.0, 1e-12);
  EXPECT_NEAR(f[0].q_error, 0.4 / std::sqrt(2.0) / std::sqrt(2.0) / 4.0, 1e-12);  // sd / sqrt(n)
  EXPECT_NEAR(f[0].bracket, 0.1 / 4.0, 1e-12);
}

TEST(FailurePoints, TheSurfaceIsTheEllipseOnTheDrySideAndTheCriticalStateLineOnTheWetSide) {
  const double m = 0.7, t = 0.15;
  EXPECT_NEAR(radius_to_surface(m, t, 1.0, 180), 1.15, 1e-12);     // tension: p' = -t
  EXPECT_NEAR(radius_to_surface(m, t, 1.0, 90), m * 1.15, 1e-12);  // q' = M (1 + t) at p' = 1
  EXPECT_NEAR(radius_to_surface(m, t, 0.5, 180), 0.65, 1e-12);     // overconsolidated: from p' = 1/2
  // 150 degrees meets the ellipse on the dry side: (p', q') on it, below the top.
  const double r = radius_to_surface(m, t, 1.0, 150);
  const double p = 1 + r * std::cos(150 * kPi / 180), q = r * std::sin(150 * kPi / 180);
  EXPECT_LT(p, 0.5 * (1 - t));
  EXPECT_NEAR(q * q, m * m * (p + t) * (1 - p), 1e-12);
  // 60 degrees, steeper than the line from (1, 0), meets the critical-state line.
  const double r60 = radius_to_surface(m, t, 1.0, 60);
  EXPECT_NEAR(r60 * std::sin(kPi / 3), m * (1 + r60 * std::cos(kPi / 3) + t), 1e-12);
  // 20 degrees is shallower than the line (tan 20 < 0.7): it compresses on without failing.
  EXPECT_FALSE(std::isfinite(radius_to_surface(m, t, 1.0, 20)));
}

TEST(FailurePoints, CamClayFitRecoversTheSurfaceThroughItsPoints) {
  const double m = 0.62, t = 0.37;
  std::vector<FailurePoint> points;
  for (double theta : {45.0, 60.0, 90.0, 120.0, 150.0, 180.0}) {
    FailurePoint f;
    f.failed = f.samples = 3;
    f.theta = theta;
    const double r = radius_to_surface(m, t, 1.0, theta);
    f.p = 1 + r * std::cos(theta * kPi / 180);
    f.q = r * std::sin(theta * kPi / 180);
    points.push_back(f);
  }
  const CamClayFit fit = fit_cam_clay(points);
  EXPECT_EQ(fit.points, 6);
  EXPECT_NEAR(fit.m, m, 2e-4);
  EXPECT_NEAR(fit.t, t, 2e-4);
  EXPECT_LT(fit.rms, 1e-3);
  EXPECT_NEAR(fit.peak_p(), 0.315, 2e-4);
  // A point off the surface: a fit error of its size.
  points[3].q *= 1.2;
  points[3].p -= 0.05;
  EXPECT_GT(fit_cam_clay(points).rms, 5e-3);
  // One point cannot fix two parameters.
  points.resize(1);
  EXPECT_EQ(fit_cam_clay(points).points, 0);
}

}  // namespace
}  // namespace cohdem
