#pragma once
// The parameters of the contact law and the state bits of a pair: plain values, without Kokkos,
// so that host code compiled by the host compiler alone (the scene, in the CUDA variant) can
// hold them.

namespace cohdem {

struct ContactParams {
  double k_n = 1e5;     // normal stiffness K_N
  double k_t = 1e5;     // tangential stiffness K_T
  double k_r = 10.0;    // rolling stiffness K_R
  double mu = 0.5;      // Coulomb friction coefficient
  double mu_r = 0.0;    // rolling friction length mu_R (0 disables rolling resistance)
  double f0 = 1.0;      // adhesion force F0 (0 disables adhesion)
  double d0 = 1e-3;     // range of the distant attraction D0
  double zeta = 0.8;    // damping ratio of the normal dashpot, from e_N
  double zeta_t = 0.0;  // damping ratio of the optional tangential dashpot (0: the model's law)
  double zeta_r = 0.0;  // damping ratio of the optional rolling dashpot (0: the model's law)

  // Samples whose laws are equal share the pair kernel's launches (dem_core.hpp).
  bool operator==(const ContactParams& o) const {
    return k_n == o.k_n && k_t == o.k_t && k_r == o.k_r && mu == o.mu && mu_r == o.mu_r && f0 == o.f0 && d0 == o.d0 &&
           zeta == o.zeta && zeta_t == o.zeta_t && zeta_r == o.zeta_r;
  }
  bool operator!=(const ContactParams& o) const { return !(*this == o); }
};

// Contact state bits stored per pair.
enum ContactState : unsigned char {
  kNoInteraction = 0,
  kDistant = 1,       // 0 <= h < D0: adhesion only
  kContact = 2,       // h < 0
  kSliding = 4,       // |F_T| at mu F_N^e
  kRollingLimit = 8,  // |Gamma| at mu_R F_N^e
};

}  // namespace cohdem
