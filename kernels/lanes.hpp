#pragma once
// Eight pairs at once: a value type over one AVX-512 register with the operators the contact
// law uses, so that the law is written once (contact_law.hpp, pair_response.hpp) and reads the
// same for one pair (double, bool) and for eight (Lanes, LaneMask). Defined only where the
// compiler targets AVX-512 for a CPU backend (COHDEM_LANES); elsewhere the scalar kernel runs.
#include "kokkos_types.hpp"

#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__) && !defined(KOKKOS_ENABLE_CUDA)
#define COHDEM_LANES 1
#include <immintrin.h>

#include "device_math.hpp"

namespace cohdem {

constexpr int kLanes = 8;
// All lanes, for the zero-masking forms of the intrinsics: GCC 12 warns falsely
// (-Wmaybe-uninitialized) inside the unmasked forms of several of them.
constexpr __mmask8 kAllLanes = 0xFF;

// One bit per lane.
struct LaneMask {
  __mmask8 bits;
};
inline LaneMask operator&(LaneMask a, LaneMask b) { return {__mmask8(a.bits & b.bits)}; }
inline LaneMask operator|(LaneMask a, LaneMask b) { return {__mmask8(a.bits | b.bits)}; }
inline LaneMask operator!(LaneMask a) { return {__mmask8(~a.bits)}; }

struct Lanes {
  __m512d v;
  Lanes() = default;
  Lanes(double x) : v(_mm512_set1_pd(x)) {}  // implicit, so that parameters mix in as in scalar code
  explicit Lanes(__m512d x) : v(x) {}
};

inline Lanes operator+(Lanes a, Lanes b) { return Lanes(_mm512_add_pd(a.v, b.v)); }
inline Lanes operator-(Lanes a, Lanes b) { return Lanes(_mm512_sub_pd(a.v, b.v)); }
inline Lanes operator*(Lanes a, Lanes b) { return Lanes(_mm512_mul_pd(a.v, b.v)); }
inline Lanes operator/(Lanes a, Lanes b) { return Lanes(_mm512_div_pd(a.v, b.v)); }
inline Lanes operator-(Lanes a) { return Lanes(_mm512_xor_pd(a.v, _mm512_set1_pd(-0.0))); }
inline LaneMask operator<(Lanes a, Lanes b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)}; }
inline LaneMask operator<=(Lanes a, Lanes b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LE_OQ)}; }
inline LaneMask operator>(Lanes a, Lanes b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ)}; }
inline LaneMask operator>=(Lanes a, Lanes b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GE_OQ)}; }

namespace dm {
inline Lanes select(LaneMask c, Lanes a, Lanes b) { return Lanes(_mm512_mask_blend_pd(c.bits, b.v, a.v)); }
inline Lanes sqrt(Lanes x) { return Lanes(_mm512_maskz_sqrt_pd(kAllLanes, x.v)); }
inline Lanes abs(Lanes x) { return Lanes(_mm512_abs_pd(x.v)); }
// The operand order of the scalar dm::min and dm::max (b < a ? b : a, a < b ? b : a), which is
// that of the instructions' NaN and signed-zero rules: the same results lane by lane.
inline Lanes min(Lanes a, Lanes b) { return Lanes(_mm512_maskz_min_pd(kAllLanes, b.v, a.v)); }
inline Lanes max(Lanes a, Lanes b) { return Lanes(_mm512_maskz_max_pd(kAllLanes, b.v, a.v)); }
}  // namespace dm

// Rows of eight doubles (one per lane) turned into columns: in[l][c] -> out[c][l].
inline void transpose_rows(__m512d r[kLanes]) {
  __m512d t[kLanes], u[kLanes];
  for (int k = 0; k < 4; ++k) {  // t[2k]: even columns of rows 2k, 2k+1 interleaved; t[2k+1]: odd
    t[2 * k] = _mm512_maskz_unpacklo_pd(kAllLanes, r[2 * k], r[2 * k + 1]);
    t[2 * k + 1] = _mm512_maskz_unpackhi_pd(kAllLanes, r[2 * k], r[2 * k + 1]);
  }
  const __m512i low = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
  const __m512i high = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  for (int h = 0; h < 2; ++h) {  // rows 0-3, then 4-7: columns {0,4}, {2,6}, {1,5}, {3,7}
    u[4 * h + 0] = _mm512_permutex2var_pd(t[4 * h + 0], low, t[4 * h + 2]);
    u[4 * h + 1] = _mm512_permutex2var_pd(t[4 * h + 0], high, t[4 * h + 2]);
    u[4 * h + 2] = _mm512_permutex2var_pd(t[4 * h + 1], low, t[4 * h + 3]);
    u[4 * h + 3] = _mm512_permutex2var_pd(t[4 * h + 1], high, t[4 * h + 3]);
  }
  constexpr int column_of[4] = {0, 2, 1, 3};
  for (int q = 0; q < 4; ++q) {
    r[column_of[q]] = _mm512_maskz_shuffle_f64x2(kAllLanes, u[q], u[4 + q], 0x44);
    r[column_of[q] + 4] = _mm512_maskz_shuffle_f64x2(kAllLanes, u[q], u[4 + q], 0xEE);
  }
}

// Two columns interleaved as pairs (x0 y0 x1 y1 ...) into out[0..15], the first `lanes` pairs.
inline void store_interleaved(double* out, Lanes x, Lanes y, int lanes) {
  const __m512i first = _mm512_set_epi64(11, 3, 10, 2, 9, 1, 8, 0);
  const __m512i second = _mm512_set_epi64(15, 7, 14, 6, 13, 5, 12, 4);
  const unsigned bits = (1u << (2 * lanes)) - 1u;
  _mm512_mask_storeu_pd(out, __mmask8(bits), _mm512_permutex2var_pd(x.v, first, y.v));
  _mm512_mask_storeu_pd(out + kLanes, __mmask8(bits >> kLanes), _mm512_permutex2var_pd(x.v, second, y.v));
}

}  // namespace cohdem
#endif
