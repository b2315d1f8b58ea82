#pragma once
// Structure-of-arrays storage of the disks, with named accessors.
#include "kokkos_types.hpp"

namespace cohdem {

// Columns of Particles::kinematics(): one row of eight doubles (one cache line) per disk.
struct KinematicsColumn {
  enum : int { kSx, kSy, kVx, kVy, kPredictedVx, kPredictedVy, kOmega, kRadius, kCount };
};
using KinematicsView = Kokkos::View<double* [KinematicsColumn::kCount], Kokkos::LayoutRight, MemSpace>;

class Particles {
 public:
  Particles() = default;
  explicit Particles(int n) { resize(n); }

  void resize(int n);
  int size() const { return n_; }

  // Reduced positions s in [0,1)^2; r = diag(L) s.
  Vec2View reduced_position() const { return s_; }
  // Velocities relative to the affine flow of the cell (real units).
  Vec2View velocity() const { return v_; }
  ScalarView rotation() const { return theta_; }
  ScalarView angular_velocity() const { return omega_; }
  ScalarView diameter() const { return d_; }
  ScalarView mass() const { return m_; }
  ScalarView inertia() const { return inertia_; }
  Vec2View force() const { return f_; }
  ScalarView torque() const { return torque_; }
  // What the pair kernel reads of each disk, a row per disk so that one load brings a disk:
  // reduced position, half-step velocity, the velocity predicted at the end of the step (seen by
  // the normal dashpot; it lives only here), angular velocity, radius. Written by pack_kinematics
  // (copy_to_device and DemCore::evaluate call it: the only ways the state changes from outside),
  // then by the first kick and drift of each step, which leaves the radius as it is.
  KinematicsView kinematics() const { return kinematics_; }

 private:
  int n_ = 0;
  Vec2View s_, v_, f_;
  ScalarView theta_, omega_, d_, m_, inertia_, torque_;
  KinematicsView kinematics_;
};

// Fills the kinematics rows from the state, with the predicted velocity equal to the velocity.
void pack_kinematics(const Particles& particles);

}  // namespace cohdem
