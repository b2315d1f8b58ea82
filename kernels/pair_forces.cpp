#include "pair_forces.hpp"

#include "features.hpp"

namespace cohdem {

void compute_pair_forces(const ContactParams& params, const Particles& particles, Contacts& contacts,
                         const PeriodicCell& cell, double dt, PartialsView pair_partials) {
  with_contact_law(params, [&](auto law) {
    using Law = decltype(law);
    const PairForceKernel<Law> kernel{law, cell, dt,
                                      particles.reduced_position(), particles.velocity(),
                                      particles.predicted_velocity(), particles.angular_velocity(),
                                      particles.diameter(), particles.mass(), particles.inertia(),
                                      contacts.first_index(), contacts.second_index(),
                                      contacts.tangential_force(), contacts.rolling_moment(),
                                      contacts.normal_force(), contacts.torque_on_first(),
                                      contacts.torque_on_second(), contacts.dashpot(), contacts.pair_force(), contacts.separation(),
                                      contacts.state(), pair_partials, contacts.size()};
    Kokkos::parallel_for("cohdem::pair_forces",
                         Kokkos::RangePolicy<ExecSpace>(0, chunk_count(contacts.size())), kernel);
  });
}

void compute_pair_constants(const ContactParams& params, const Particles& particles, Contacts& contacts) {
  const ContactLaw<false, false> law{params};
  IndexView i = contacts.first_index(), j = contacts.second_index();
  ScalarView m = particles.mass(), alpha = contacts.dashpot();
  Kokkos::parallel_for(
      "cohdem::pair_constants", Kokkos::RangePolicy<ExecSpace>(0, contacts.size()),
      KOKKOS_LAMBDA(int p) { alpha(p) = law.dashpot(m(i(p)), m(j(p))); });
}

}  // namespace cohdem
