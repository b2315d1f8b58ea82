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

TEST(FailurePoints, CamClayFitRecoversTheEllipseThroughItsPoints) {
  const double m = 0.7, t = 0.15;
  std::vector<FailurePoint> points;
  for (double p : {-0.1, 0.1, 0.3, 0.5, 0.8}) {
    FailurePoint f;
    f.failed = f.samples = 3;
    f.p = p;
    f.q = m * std::sqrt((p + t) * (1 - p));
    points.push_back(f);
  }
  const CamClayFit c = fit_cam_clay(points);
  EXPECT_EQ(c.points, 5);
  EXPECT_NEAR(c.m, m, 1e-12);
  EXPECT_NEAR(c.t, t, 1e-12);
  EXPECT_LT(c.rms, 1e-12);
  EXPECT_NEAR(c.peak_p(), 0.425, 1e-12);
  // Points off the ellipse: a fit error of their size.
  points[2].q *= 1.1;
  EXPECT_GT(fit_cam_clay(points).rms, 1e-3);
}

}  // namespace
}  // namespace cohdem
