#pragma once
// Structure-of-arrays storage of the disks, with named accessors.
#include "disk_fields.hpp"
#include "kokkos_types.hpp"

namespace cohdem {

// Columns of Particles::kinematics(): one row of eight doubles (one cache line) per disk.
struct KinematicsColumn {
  enum : int { kSx, kSy, kVx, kVy, kPredictedVx, kPredictedVy, kOmega, kRadius, kCount };
};
using KinematicsView = Kokkos::View<double * [KinematicsColumn::kCount], Kokkos::LayoutRight, MemSpace>;

class Particles {
 public:
  Particles() = default;
  explicit Particles(int n) { resize(n); }

  void resize(int n);
  int size() const { return n_; }

  // One accessor per row of disk_fields.hpp: reduced_position(), velocity(), rotation(),
  // angular_velocity(), diameter(), mass(), inertia(), force(), torque().
#define COHDEM_DISK_SCALAR(accessor, T, column, unit, flags) \
  Kokkos::View<T*, MemSpace> accessor() const { return accessor##_; }
#define COHDEM_DISK_VECTOR(accessor, T, column_x, column_y, unit, flags) \
  Kokkos::View<T* [2], MemSpace> accessor() const { return accessor##_; }
  COHDEM_DISK_FIELDS(COHDEM_DISK_SCALAR, COHDEM_DISK_VECTOR)
#undef COHDEM_DISK_SCALAR
#undef COHDEM_DISK_VECTOR

  // What the pair kernel reads of each disk, a row per disk so that one load brings a disk:
  // reduced position, half-step velocity, the velocity predicted at the end of the step (seen by
  // the normal dashpot; it lives only here), angular velocity, radius. Written by pack_kinematics
  // (copy_to_device and DemCore::evaluate call it: the only ways the state changes from outside),
  // then by the first kick and drift of each step, which leaves the radius as it is.
  KinematicsView kinematics() const { return kinematics_; }

 private:
  int n_ = 0;
#define COHDEM_DISK_SCALAR(accessor, T, column, unit, flags) Kokkos::View<T*, MemSpace> accessor##_;
#define COHDEM_DISK_VECTOR(accessor, T, column_x, column_y, unit, flags) Kokkos::View<T* [2], MemSpace> accessor##_;
  COHDEM_DISK_FIELDS(COHDEM_DISK_SCALAR, COHDEM_DISK_VECTOR)
#undef COHDEM_DISK_SCALAR
#undef COHDEM_DISK_VECTOR
  KinematicsView kinematics_;
};

// Fills the kinematics rows from the state, with the predicted velocity equal to the velocity.
void pack_kinematics(const Particles& particles);

}  // namespace cohdem
