#pragma once
// The failure points of yield-surface probes ([path] type "probe", docs/SCENES.md): in each
// direction of a probe, the failure stress lies between the last state held and the state that
// failed; over samples, their means and errors; and the modified Cam-clay surface fitted to them,
// normalised by the consolidation pressure (docs/NUMERICS.md, "Yield-surface probes").
#include <vector>

#include "host/state/state_record.hpp"

namespace cohdem {

// One direction of one sample's probe. Stresses are the imposed ones, absolute.
struct ProbeDirection {
  double consolidation = 0;  // p_c: the pressure of the state the probe's unloading started from (p0 OCR)
  double p0 = 0, theta = 0;  // the probe's start and its direction, degrees
  bool failed = false;       // false: it reached path.max without failing (no failure point)
  double held_p = 0, held_q = 0;      // the last state held (the start itself if the first failed)
  double failed_p = 0, failed_q = 0;  // the failed state
  // The failure point's estimate: the bracket's midpoint, and half its length.
  double p() const { return 0.5 * (held_p + failed_p); }
  double q() const { return 0.5 * (held_q + failed_q); }
  double bracket() const;
};

// The probe directions of one run file's records (RunFile::read_records, in order), each
// direction's states in the order they were run. `ocr` is the scene's path.OCR.
std::vector<ProbeDirection> probe_directions(const std::vector<StateRecord>& records, double ocr);

// One (consolidation pressure, direction) over samples, normalised by the consolidation pressure.
struct FailurePoint {
  double consolidation = 0, theta = 0;
  int samples = 0, failed = 0;        // directions seen, and those that failed
  double p = 0, q = 0;                // mean failure point over the failed ones, / p_c
  double p_error = 0, q_error = 0;    // standard error of the mean over samples (0 for one)
  double bracket = 0;                 // the mean half-bracket, / p_c: the resolution of `step`
  double start = 1;                   // the probe's start p0 / p_c = 1 / OCR
};
std::vector<FailurePoint> failure_points(const std::vector<ProbeDirection>& directions);

// The modified Cam-clay surface of a normally consolidated sample with a tensile intercept, in
// p' = p / p_c, q' = q / p_c: the yield ellipse q'^2 = M^2 (p' + t)(1 - p') through the
// consolidation point (1, 0) and the tensile one (-t, 0), which a probe meets on its dry side
// (p' below the top, (1 - t) / 2), where the sample softens and fails as it yields; and the
// critical-state line q' = M (p' + t), through the top, where a probe that compresses the sample
// (hardening it) fails. A probe from (s, 0), s = 1 / OCR, in direction theta meets it at a
// distance r(theta; M, t) (radius_to_surface); M and t minimise the squared differences of the
// failure points' distances from that (a grid, then a finer one about its best), and the fit
// error is their rms (docs/NUMERICS.md, "Yield-surface probes").
struct CamClayFit {
  int points = 0;
  double m = 0, t = 0;  // the critical-state slope M, the tensile intercept t
  double rms = 0;       // rms over the points of their distance from the start less r(theta)
  double peak_p() const { return 0.5 * (1 - t); }  // the critical state, where the ellipse peaks
  double peak_q() const { return 0.5 * m * (1 + t); }
};
// The distance from (s, 0) to the surface along theta (degrees, q >= 0 for theta in [0, 180]);
// infinite where the ray never meets it (a compression steeper than the critical-state line).
double radius_to_surface(double m, double t, double s, double theta);
CamClayFit fit_cam_clay(const std::vector<FailurePoint>& points);

}  // namespace cohdem
