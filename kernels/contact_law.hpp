#pragma once
// The contact law of one pair (MODEL.md section 3) as a value type with inline pieces, callable from
// a kernel or from a unit test with two disks. Sign convention: normal forces positive in
// compression; F_T is the component along t = n rotated by +90 degrees of the force on j from i.
#include "contact_params.hpp"
#include "device_math.hpp"
#include "lanes.hpp"  // the dm:: overloads for Lanes, found where the templates are defined

namespace cohdem {

template <bool Adhesion, bool Rolling>
struct ContactLaw {
  static constexpr bool adhesion = Adhesion;
  static constexpr bool rolling = Rolling;
  ContactParams p;

  // Largest positive gap that still interacts.
  KOKKOS_INLINE_FUNCTION double range() const { return Adhesion ? p.d0 : 0.0; }

  // The pieces below take R = double (one pair) or R = Lanes (eight pairs, lanes.hpp).
  template <class R>
  KOKKOS_INLINE_FUNCTION R elastic(R h) const {
    return dm::select(h < 0.0, -p.k_n * h, R(0.0));
  }

  template <class R>
  KOKKOS_INLINE_FUNCTION R attraction(R h) const {
    if (!Adhesion) return R(0.0);
    const R ramp = -p.f0 * (1.0 - h / p.d0);
    return dm::select(h <= 0.0, R(-p.f0), dm::select(h < p.d0, ramp, R(0.0)));
  }

  // alpha_N = 2 zeta sqrt(m_ij K_N), constant per pair (the kernel reads it precomputed).
  KOKKOS_INLINE_FUNCTION double dashpot(double m_i, double m_j) const {
    return 2.0 * p.zeta * dm::sqrt(m_i * m_j / (m_i + m_j) * p.k_n);
  }
  // F_N^v = -alpha_N dh/dt; acts only in contact.
  template <class R>
  KOKKOS_INLINE_FUNCTION R viscous(R h, R h_rate, R alpha) const {
    return dm::select(h < 0.0, -alpha * h_rate, R(0.0));
  }

  // Incremental tangential force, clipped by the elastic normal force. Sets *sliding when clipped.
  // Selects, not branches: a clip that is rarely taken costs no misprediction either way.
  template <class R, class Mask>
  KOKKOS_INLINE_FUNCTION R tangential(R f_t, R slip_increment, R f_ne, Mask* sliding) const {
    f_t = f_t - p.k_t * slip_increment;
    const R bound = p.mu * f_ne;
    *sliding = dm::abs(f_t) > bound;
    return dm::min(dm::max(f_t, -bound), bound);
  }

  // Optional tangential dashpot coefficient 2 zeta_t sqrt(m_ij K_T), constant per pair; the
  // dashpot acts on the slip rate below the Coulomb threshold only, so it vanishes at rest.
  KOKKOS_INLINE_FUNCTION double tangential_dashpot(double m_i, double m_j) const {
    return 2.0 * p.zeta_t * dm::sqrt(m_i * m_j / (m_i + m_j) * p.k_t);
  }

  // Optional rolling dashpot coefficient 2 zeta_r sqrt(I_ij K_R), constant per pair, acting on
  // omega_i - omega_j below the rolling threshold only: it vanishes at rest, so equilibrium states
  // are those of the model's law.
  KOKKOS_INLINE_FUNCTION double rolling_dashpot(double i_i, double i_j) const {
    return Rolling ? 2.0 * p.zeta_r * dm::sqrt(i_i * i_j / (i_i + i_j) * p.k_r) : 0.0;
  }

  // Whether either optional dashpot is on (the pair kernel skips them otherwise).
  KOKKOS_INLINE_FUNCTION bool extra_dashpots() const { return p.zeta_t != 0.0 || (Rolling && p.zeta_r != 0.0); }

  // Incremental rolling moment from the relative rotation increment (omega_i - omega_j) dt.
  template <class R, class Mask>
  KOKKOS_INLINE_FUNCTION R rolling_moment(R gamma, R rotation_increment, R f_ne, Mask* limit) const {
    if (!Rolling) {
      *limit = Mask{};  // false
      return R(0.0);
    }
    gamma = gamma - p.k_r * rotation_increment;
    const R bound = p.mu_r * f_ne;
    *limit = dm::abs(gamma) > bound;
    return dm::min(dm::max(gamma, -bound), bound);
  }
};

}  // namespace cohdem
