#pragma once
// The contact kernel: one pass over the candidate pairs that evaluates the contact law, updates
// the history and writes per-pair forces, torques and separations, plus chunk pair counts.
#include "chunk_sums.hpp"
#include "contacts.hpp"
#include "pair_response.hpp"
#include "particles.hpp"

#include <vector>

namespace cohdem {

// Which loop evaluates the pairs: eight at a time in AVX-512 lanes where the build has them
// (pair_lanes.hpp), or one at a time. Both apply the same law (pair_response.hpp); they differ
// only in the rounding of the fused multiply-adds the compiler forms.
enum class PairLoop { kBest, kScalar };

// Whether this build has the AVX-512 loop.
bool pair_lanes_available();

// Evaluates all pairs at the current positions (Particles::kinematics()). `dt` scales the
// tangential and rolling increments (the half-step velocities times dt are the displacements of
// the step); dt = 0 evaluates without updating the history.
void compute_pair_forces(const ContactParams& params, const Particles& particles, Contacts& contacts,
                         const PeriodicCell& cell, double dt, PartialsView pair_partials,
                         PairLoop loop = PairLoop::kBest);

// One sample's share of a batched evaluation: its disks, pairs, cell, step and chunk partials.
struct PairJob {
  const Particles* particles;
  Contacts* contacts;
  PeriodicCell cell;
  double dt;
  PartialsView pair_partials;
};

// compute_pair_forces for several samples of the same contact law in one launch per kMaxBatch
// samples (batched_launch.hpp): each sample's pairs evaluated exactly as alone.
void compute_pair_forces(const ContactParams& params, const std::vector<PairJob>& jobs,
                         PairLoop loop = PairLoop::kBest);

// Fills the per-pair constants (dashpot coefficients) after a neighbor build.
void compute_pair_constants(const ContactParams& params, const Particles& particles, Contacts& contacts);

// The eight-lane loop over pairs [begin, end) of a chunk (pair_lanes.hpp).
template <bool Dashpots, class Kernel>
void evaluate_lanes(const Kernel& k, int begin, int end, int& interacting, int& touching);

template <class Law>
struct PairForceKernel {
  Law law;
  PeriodicCell cell;
  double dt;
  KinematicsView kin;
  IndexView pi, pj;
  ScalarView f_t, gamma, f_n, torque_i, torque_j, alpha, alpha_t, alpha_r;
  Vec2View f_pair, r_pair;
  StateView state;
  PartialsView partials;
  int n_pairs;
  bool lanes;  // the AVX-512 loop (only where the build has it)

  KOKKOS_INLINE_FUNCTION void operator()(int chunk) const {
    const int begin = chunk * kChunk, end = dm::min(n_pairs, begin + kChunk);
    int interacting = 0, touching = 0;
    const bool dashpots = law.extra_dashpots();
#if defined(COHDEM_LANES)
    if (lanes) {
      if (dashpots) {
        evaluate_lanes<true>(*this, begin, end, interacting, touching);
      } else {
        evaluate_lanes<false>(*this, begin, end, interacting, touching);
      }
    } else
#endif
        if (dashpots) {
      evaluate<true>(begin, end, interacting, touching);
    } else {
      evaluate<false>(begin, end, interacting, touching);
    }
    partials(chunk, kInteracting) = interacting;
    partials(chunk, kTouching) = touching;
  }

  KOKKOS_INLINE_FUNCTION DiskKinematics<double> disk(int k) const {
    using C = KinematicsColumn;
    return {kin(k, C::kSx),          kin(k, C::kSy),          kin(k, C::kVx),    kin(k, C::kVy),
            kin(k, C::kPredictedVx), kin(k, C::kPredictedVy), kin(k, C::kOmega), kin(k, C::kRadius)};
  }

  KOKKOS_INLINE_FUNCTION void clear(int p) const {
    f_t(p) = 0.0;
    gamma(p) = 0.0;
    f_n(p) = 0.0;
    f_pair(p, 0) = 0.0;
    f_pair(p, 1) = 0.0;
    r_pair(p, 0) = 0.0;
    r_pair(p, 1) = 0.0;
    torque_i(p) = 0.0;
    torque_j(p) = 0.0;
    state(p) = kNoInteraction;
  }

  // Pairs out of reach leave early (most candidate pairs of a loose state).
  template <bool Dashpots>
  KOKKOS_INLINE_FUNCTION void evaluate(int begin, int end, int& interacting_out, int& touching_out) const {
    int interacting = 0, touching = 0;
    for (int p = begin; p < end; ++p) {
      const DiskKinematics<double> a = disk(pi(p)), b = disk(pj(p));
      const PairGeometry<double> g = pair_geometry(law, cell, a, b);
      if (!(g.r2 < g.reach * g.reach)) {
        clear(p);
        continue;
      }
      const PairHistory<double> old{f_t(p), gamma(p), alpha(p), Dashpots ? alpha_t(p) : 0.0,
                                    Dashpots ? alpha_r(p) : 0.0};
      const PairResponse<double, bool> r = respond<Dashpots>(law, cell, dt, g, a, b, old);
      f_t(p) = r.f_t;
      gamma(p) = r.gamma;
      f_n(p) = r.f_n;
      f_pair(p, 0) = r.fx;
      f_pair(p, 1) = r.fy;
      torque_i(p) = r.torque_i;
      torque_j(p) = r.torque_j;
      r_pair(p, 0) = g.rx;
      r_pair(p, 1) = g.ry;
      const int contact_state =
          kContact | (r.sliding ? kSliding : 0) | (Law::rolling && r.rolling_limit ? kRollingLimit : 0);
      state(p) = static_cast<unsigned char>(r.contact ? contact_state : kDistant);
      ++interacting;
      touching += r.contact ? 1 : 0;
    }
    interacting_out = interacting;
    touching_out = touching;
  }
};

// Whether `job` runs the eight-lane loop under `loop`; throws std::logic_error where its rows
// are padded (the lane loop addresses them through raw pointers).
bool pair_lanes_for(const PairJob& job, PairLoop loop);

// The dashpot coefficients of pair p, set at each build (compute_pair_constants; the team path's
// build calls it pair by pair). A functor, not a lambda: nvcc refuses device lambdas inside the
// generic lambda of with_contact_law.
template <class Law>
struct PairConstantsKernel {
  Law law;
  IndexView i, j;
  ScalarView m, inertia, alpha, alpha_t, alpha_r;

  KOKKOS_INLINE_FUNCTION void operator()(int p) const {
    alpha(p) = law.dashpot(m(i(p)), m(j(p)));
    alpha_t(p) = law.tangential_dashpot(m(i(p)), m(j(p)));
    alpha_r(p) = law.rolling_dashpot(inertia(i(p)), inertia(j(p)));
  }
};

// The constants kernel of the pairs of `contacts` among `particles`.
template <class Law>
PairConstantsKernel<Law> pair_constants_kernel(const Law& law, const Particles& particles, const Contacts& contacts) {
  return PairConstantsKernel<Law>{law,
                                  contacts.first_index(),
                                  contacts.second_index(),
                                  particles.mass(),
                                  particles.inertia(),
                                  contacts.dashpot(),
                                  contacts.tangential_dashpot(),
                                  contacts.rolling_dashpot()};
}

// The pair kernel of one sample's job.
template <class Law>
PairForceKernel<Law> pair_force_kernel(const Law& law, const PairJob& job, bool lanes) {
  const Contacts& c = *job.contacts;
  return PairForceKernel<Law>{law,
                              job.cell,
                              job.dt,
                              job.particles->kinematics(),
                              c.first_index(),
                              c.second_index(),
                              c.tangential_force(),
                              c.rolling_moment(),
                              c.normal_force(),
                              c.torque_on_first(),
                              c.torque_on_second(),
                              c.dashpot(),
                              c.tangential_dashpot(),
                              c.rolling_dashpot(),
                              c.pair_force(),
                              c.separation(),
                              c.state(),
                              job.pair_partials,
                              c.size(),
                              lanes};
}

}  // namespace cohdem
