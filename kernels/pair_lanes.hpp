#pragma once
// The contact kernel eight pairs at a time in AVX-512 lanes: each disk's kinematics row is one
// 64-byte load, eight rows are transposed into eight columns, and the law (pair_response.hpp)
// runs on the columns. Gathered loads, which the compiler's own vectorization needs, were slower
// than the scalar loop; the transposed rows are not (docs/PERFORMANCE.md).
#include "pair_forces.hpp"

#if defined(COHDEM_LANES)
namespace cohdem {

// The kinematics of the disks `index[0..7]` as columns.
inline DiskKinematics<Lanes> load_disks(const double* rows, const int* index) {
  __m512d r[kLanes];
  for (int l = 0; l < kLanes; ++l) r[l] = _mm512_loadu_pd(rows + KinematicsColumn::kCount * index[l]);
  transpose_rows(r);
  using C = KinematicsColumn;
  return {Lanes(r[C::kSx]),          Lanes(r[C::kSy]),          Lanes(r[C::kVx]),    Lanes(r[C::kVy]),
          Lanes(r[C::kPredictedVx]), Lanes(r[C::kPredictedVy]), Lanes(r[C::kOmega]), Lanes(r[C::kRadius])};
}

inline Lanes load_lanes(const double* x, __mmask8 valid) { return Lanes(_mm512_maskz_loadu_pd(valid, x)); }
inline void store_lanes(double* x, __mmask8 valid, Lanes v) { _mm512_mask_storeu_pd(x, valid, v.v); }

template <bool Dashpots, class Kernel>
void evaluate_lanes(const Kernel& k, int begin, int end, int& interacting_out, int& touching_out) {
  using Law = decltype(k.law);
  const double* rows = k.kin.data();
  double *f_t = k.f_t.data(), *gamma = k.gamma.data(), *f_n = k.f_n.data();
  double *torque_i = k.torque_i.data(), *torque_j = k.torque_j.data();
  double *f_pair = k.f_pair.data(), *r_pair = k.r_pair.data();
  unsigned char* state = k.state.data();
  const Lanes zero(0.0);
  int interacting = 0, touching = 0;
  for (int p = begin; p < end; p += kLanes) {
    const int count = dm::min(kLanes, end - p);
    const __mmask8 valid = __mmask8((1u << count) - 1u);
    alignas(32) int i[kLanes], j[kLanes];  // lanes past the end read disk 0, their results unused
    _mm256_store_si256(reinterpret_cast<__m256i*>(i), _mm256_maskz_loadu_epi32(valid, k.pi.data() + p));
    _mm256_store_si256(reinterpret_cast<__m256i*>(j), _mm256_maskz_loadu_epi32(valid, k.pj.data() + p));
    const DiskKinematics<Lanes> a = load_disks(rows, i), b = load_disks(rows, j);
    const PairGeometry<Lanes> g = pair_geometry(k.law, k.cell, a, b);
    const LaneMask near = LaneMask{valid} & (g.r2 < g.reach * g.reach);
    PairResponse<Lanes, LaneMask> r{zero, zero, zero, zero, zero, zero, zero, {0}, {0}, {0}};
    if (near.bits) {  // groups out of reach (most of a loose state) skip the law
      const PairHistory<Lanes> old{load_lanes(f_t + p, valid), load_lanes(gamma + p, valid),
                                   load_lanes(k.alpha.data() + p, valid),
                                   Dashpots ? load_lanes(k.alpha_t.data() + p, valid) : zero,
                                   Dashpots ? load_lanes(k.alpha_r.data() + p, valid) : zero};
      r = respond<Dashpots>(k.law, k.cell, k.dt, g, a, b, old);
    }
    // Pairs out of reach store zeros, as the scalar loop's clear() (their f_t and gamma are
    // zero already: h >= 0 there).
    store_lanes(f_t + p, valid, r.f_t);
    store_lanes(gamma + p, valid, r.gamma);
    store_lanes(f_n + p, valid, dm::select(near, r.f_n, zero));
    store_lanes(torque_i + p, valid, dm::select(near, r.torque_i, zero));
    store_lanes(torque_j + p, valid, dm::select(near, r.torque_j, zero));
    store_interleaved(f_pair + 2 * p, dm::select(near, r.fx, zero), dm::select(near, r.fy, zero), count);
    store_interleaved(r_pair + 2 * p, dm::select(near, g.rx, zero), dm::select(near, g.ry, zero), count);
    const LaneMask contact = near & r.contact;
    const LaneMask rolling_limit = Law::rolling ? contact & r.rolling_limit : LaneMask{0};
    __m128i bytes = _mm_maskz_set1_epi8(near.bits, kDistant);
    bytes = _mm_mask_set1_epi8(bytes, contact.bits, kContact);
    bytes = _mm_or_si128(bytes, _mm_maskz_set1_epi8((contact & r.sliding).bits, kSliding));
    bytes = _mm_or_si128(bytes, _mm_maskz_set1_epi8(rolling_limit.bits, kRollingLimit));
    _mm_mask_storeu_epi8(state + p, valid, bytes);
    interacting += __builtin_popcount(near.bits);
    touching += __builtin_popcount(contact.bits);
  }
  interacting_out = interacting;
  touching_out = touching;
}

}  // namespace cohdem
#endif
