#include "particles.hpp"

namespace cohdem {

void Particles::resize(int n) {
  n_ = n;
  // Every row of disk_fields.hpp, labelled by its accessor.
#define COHDEM_DISK_ALLOCATE(accessor, ...) accessor##_ = decltype(accessor##_)(#accessor, n);
  COHDEM_DISK_FIELDS(COHDEM_DISK_ALLOCATE, COHDEM_DISK_ALLOCATE)
#undef COHDEM_DISK_ALLOCATE
  kinematics_ = KinematicsView("kinematics", n);
}

void pack_kinematics(const Particles& particles) {
  using C = KinematicsColumn;
  const KinematicsView kin = particles.kinematics();
  const Vec2View s = particles.reduced_position(), v = particles.velocity();
  const ScalarView omega = particles.angular_velocity(), d = particles.diameter();
  Kokkos::parallel_for(
      "cohdem::pack_kinematics", Kokkos::RangePolicy<ExecSpace>(0, particles.size()), KOKKOS_LAMBDA(int k) {
        kin(k, C::kSx) = s(k, 0);
        kin(k, C::kSy) = s(k, 1);
        kin(k, C::kVx) = kin(k, C::kPredictedVx) = v(k, 0);
        kin(k, C::kVy) = kin(k, C::kPredictedVy) = v(k, 1);
        kin(k, C::kOmega) = omega(k);
        kin(k, C::kRadius) = 0.5 * d(k);
      });
}

}  // namespace cohdem
