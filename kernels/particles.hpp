#pragma once
// Structure-of-arrays storage of the disks, with named accessors.
#include "kokkos_types.hpp"

namespace cohdem {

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
  // Velocity predicted at the end of the step, seen by the normal dashpot.
  Vec2View predicted_velocity() const { return v_pred_; }
  ScalarView rotation() const { return theta_; }
  ScalarView angular_velocity() const { return omega_; }
  ScalarView diameter() const { return d_; }
  ScalarView mass() const { return m_; }
  ScalarView inertia() const { return inertia_; }
  Vec2View force() const { return f_; }
  ScalarView torque() const { return torque_; }

 private:
  int n_ = 0;
  Vec2View s_, v_, v_pred_, f_;
  ScalarView theta_, omega_, d_, m_, inertia_, torque_;
};

}  // namespace cohdem
