#include "pair_forces.hpp"

#include <stdexcept>

#include "features.hpp"
#include "pair_lanes.hpp"

namespace cohdem {

bool pair_lanes_available() {
#if defined(COHDEM_LANES)
  return true;
#else
  return false;
#endif
}

void compute_pair_forces(const ContactParams& params, const Particles& particles, Contacts& contacts,
                         const PeriodicCell& cell, double dt, PartialsView pair_partials, PairLoop loop) {
  const bool lanes = loop == PairLoop::kBest && pair_lanes_available();
  // The lane loop addresses rows through raw pointers: they must be unpadded.
  if (lanes && (particles.kinematics().stride(0) != KinematicsColumn::kCount || contacts.pair_force().stride(0) != 2 ||
                contacts.separation().stride(0) != 2)) {
    throw std::logic_error("compute_pair_forces: padded kinematics or pair rows");
  }
  with_contact_law(params, [&](auto law) {
    using Law = decltype(law);
    const PairForceKernel<Law> kernel{law,
                                      cell,
                                      dt,
                                      particles.kinematics(),
                                      contacts.first_index(),
                                      contacts.second_index(),
                                      contacts.tangential_force(),
                                      contacts.rolling_moment(),
                                      contacts.normal_force(),
                                      contacts.torque_on_first(),
                                      contacts.torque_on_second(),
                                      contacts.dashpot(),
                                      contacts.tangential_dashpot(),
                                      contacts.rolling_dashpot(),
                                      contacts.pair_force(),
                                      contacts.separation(),
                                      contacts.state(),
                                      pair_partials,
                                      contacts.size(),
                                      lanes};
    Kokkos::parallel_for("cohdem::pair_forces", Kokkos::RangePolicy<ExecSpace>(0, chunk_count(contacts.size())),
                         kernel);
  });
}

// A functor, not a lambda: nvcc refuses device lambdas inside the generic lambda of with_contact_law.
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

void compute_pair_constants(const ContactParams& params, const Particles& particles, Contacts& contacts) {
  with_contact_law(params, [&](auto law) {
    const PairConstantsKernel<decltype(law)> kernel{law,
                                                    contacts.first_index(),
                                                    contacts.second_index(),
                                                    particles.mass(),
                                                    particles.inertia(),
                                                    contacts.dashpot(),
                                                    contacts.tangential_dashpot(),
                                                    contacts.rolling_dashpot()};
    Kokkos::parallel_for("cohdem::pair_constants", Kokkos::RangePolicy<ExecSpace>(0, contacts.size()), kernel);
  });
}

}  // namespace cohdem
