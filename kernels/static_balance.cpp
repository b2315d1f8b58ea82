#include "static_balance.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "chunk_sums.hpp"
#include "device_math.hpp"

namespace cohdem {
namespace {

enum BalanceSlot { kForce2, kMoment, kDashpotForce2, kDashpotMoment, kWxx, kWxy, kWyx, kWyy, kBalanceSlots };

// Static force on j from i of pair p: F_N n + F_T t, t = n rotated by +90 degrees.
KOKKOS_INLINE_FUNCTION void static_pair_force(const Vec2View& r, const ScalarView& f_n, const ScalarView& f_t, int p,
                                              double& fx, double& fy) {
  const double inv = 1.0 / dm::sqrt(r(p, 0) * r(p, 0) + r(p, 1) * r(p, 1));
  const double nx = r(p, 0) * inv, ny = r(p, 1) * inv;
  fx = f_n(p) * nx - f_t(p) * ny;
  fy = f_n(p) * ny + f_t(p) * nx;
}

}  // namespace

StaticBalance static_balance(const Particles& particles, const Contacts& contacts) {
  const int n = particles.size();
  const Vec2View f = particles.force(), r = contacts.separation();
  const ScalarView torque = particles.torque(), d = particles.diameter();
  const ScalarView f_n = contacts.normal_force(), f_t = contacts.tangential_force(), gamma = contacts.rolling_moment();
  const IndexView first_off = contacts.first_offset(), second_off = contacts.second_offset();
  const IndexView second_pairs = contacts.second_pairs();
  const StateView state = contacts.state();
  const PartialsView partials("static_balance_partials", std::max(1, chunk_count(n)), kBalanceSlots);
  Kokkos::parallel_for(
      "cohdem::static_balance", Kokkos::RangePolicy<ExecSpace>(0, chunk_count(n)), KOKKOS_LAMBDA(int chunk) {
        double max_f2 = 0.0, max_t = 0.0, max_df2 = 0.0, max_dt = 0.0;
        double wxx = 0.0, wxy = 0.0, wyx = 0.0, wyy = 0.0;
        const int stop = dm::min(n, (chunk + 1) * kChunk);
        for (int k = chunk * kChunk; k < stop; ++k) {
          const double radius = 0.5 * d(k);
          double fx = 0.0, fy = 0.0, t = 0.0;
          for (int q = second_off(k); q < second_off(k + 1); ++q) {  // k is j: force on j
            const int p = second_pairs(q);
            if (!state(p)) continue;  // out of reach: no force, and no direction
            double px, py;
            static_pair_force(r, f_n, f_t, p, px, py);
            fx += px;
            fy += py;
            t += -radius * f_t(p) - gamma(p);
          }
          for (int p = first_off(k); p < first_off(k + 1); ++p) {  // k is i: reaction
            if (!state(p)) continue;
            double px, py;
            static_pair_force(r, f_n, f_t, p, px, py);
            fx -= px;
            fy -= py;
            t += -radius * f_t(p) + gamma(p);
            wxx += px * r(p, 0);  // each pair counted once, at its first disk
            wxy += px * r(p, 1);
            wyx += py * r(p, 0);
            wyy += py * r(p, 1);
          }
          const double dfx = f(k, 0) - fx, dfy = f(k, 1) - fy;
          max_f2 = dm::max(max_f2, fx * fx + fy * fy);
          max_t = dm::max(max_t, dm::abs(t));
          max_df2 = dm::max(max_df2, dfx * dfx + dfy * dfy);
          max_dt = dm::max(max_dt, dm::abs(torque(k) - t));
        }
        partials(chunk, kForce2) = max_f2;
        partials(chunk, kMoment) = max_t;
        partials(chunk, kDashpotForce2) = max_df2;
        partials(chunk, kDashpotMoment) = max_dt;
        partials(chunk, kWxx) = wxx;
        partials(chunk, kWxy) = wxy;
        partials(chunk, kWyx) = wyx;
        partials(chunk, kWyy) = wyy;
      });
  static const std::vector<bool> is_max = {true, true, true, true, false, false, false, false};
  const std::vector<double> total = combine_partials(partials, is_max);
  StaticBalance b;
  b.max_force = std::sqrt(total[kForce2]);
  b.max_moment = total[kMoment];
  b.max_dashpot_force = std::sqrt(total[kDashpotForce2]);
  b.max_dashpot_moment = total[kDashpotMoment];
  b.virial[0][0] = total[kWxx];
  b.virial[0][1] = total[kWxy];
  b.virial[1][0] = total[kWyx];
  b.virial[1][1] = total[kWyy];
  return b;
}

}  // namespace cohdem
