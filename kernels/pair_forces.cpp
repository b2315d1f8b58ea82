#include "pair_forces.hpp"

#include <stdexcept>

#include "batched_launch.hpp"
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
  compute_pair_forces(params, {PairJob{&particles, &contacts, cell, dt, pair_partials}}, loop);
}

bool pair_lanes_for(const PairJob& job, PairLoop loop) {
  const bool lanes = loop == PairLoop::kBest && pair_lanes_available();
  if (lanes && (job.particles->kinematics().stride(0) != KinematicsColumn::kCount ||
                job.contacts->pair_force().stride(0) != 2 || job.contacts->separation().stride(0) != 2)) {
    throw std::logic_error("compute_pair_forces: padded kinematics or pair rows");
  }
  return lanes;
}

void compute_pair_forces(const ContactParams& params, const std::vector<PairJob>& jobs, PairLoop loop) {
  std::vector<bool> lanes;
  for (const PairJob& job : jobs) lanes.push_back(pair_lanes_for(job, loop));
  with_contact_law(params, [&](auto law) {
    using Law = decltype(law);
    std::vector<PairForceKernel<Law>> kernels;
    std::vector<int> chunks;
    for (size_t k = 0; k < jobs.size(); ++k) {
      kernels.push_back(pair_force_kernel(law, jobs[k], lanes[k]));
      chunks.push_back(chunk_count(jobs[k].contacts->size()));
    }
    launch_batched("cohdem::pair_forces", kernels, chunks);
  });
}

void compute_pair_constants(const ContactParams& params, const Particles& particles, Contacts& contacts) {
  with_contact_law(params, [&](auto law) {
    const auto kernel = pair_constants_kernel(law, particles, contacts);
    Kokkos::parallel_for("cohdem::pair_constants", Kokkos::RangePolicy<ExecSpace>(0, contacts.size()), kernel);
  });
}

}  // namespace cohdem
