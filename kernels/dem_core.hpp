#pragma once
// The particle system as the kernels see it: disks, pair list with history, neighbor search and
// the step kernels. The cell's motion is decided by the caller (host/), passed in by value.
#include <exception>
#include <vector>

#include "chunk_sums.hpp"
#include "contact_law.hpp"
#include "neighbor_list.hpp"
#include "pair_forces.hpp"
#include "snapshot.hpp"
#include "static_balance.hpp"

namespace cohdem {

// Deterministic totals of one force evaluation (and of the kick that follows it).
struct StepTotals {
  double virial[2][2] = {{0, 0}, {0, 0}};  // sum over pairs of F_ij^a r_ij^b
  // How the virial answers a change of the cell's rates within a step, through the normal
  // dashpots of the contacts: over the components c = (xx, yy, xy) of the virial and the rates
  // d = (e1, e2, shear) of PeriodicCell, d virial_c / d rate_d = -viscous[c][d], the sum over
  // contacts of alpha_N q_c q_d / |r|^2 with q = (r_x^2, r_y^2, r_x r_y), a symmetric matrix
  // (host/dynamics/cell_control.hpp treats it implicitly).
  double viscous[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double kinetic_translation = 0.0, kinetic_rotation = 0.0;
  double free_rotation = 0.0;  // rotational energy of disks without any interacting pair
  double max_force = 0.0, max_torque = 0.0;
  double momentum[2] = {0.0, 0.0}, mass = 0.0;  // after the kick, relative to the affine flow
  int interacting = 0;                          // pairs with h < D0 (contacts and distant attractions)
  int touching = 0;                             // contacts, h < 0
};

class DemCore;

// One sample's step in a batch (DemCore::step_together): the arguments of DemCore::step, and the
// totals it returns.
struct StepRequest {
  DemCore* core = nullptr;
  double dt = 0.0;
  PeriodicCell mid, after;
  StepTotals totals;
  // Set when this sample's step failed (a neighbor rebuild in a cell too small: CellTooSmall);
  // the others of the batch go on. Its state is then that of a step cut short.
  std::exception_ptr error;
};

class DemCore {
 public:
  DemCore(const ContactParams& params, const NeighborSettings& neighbors);

  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  const Contacts& contacts() const { return contacts_; }
  const ContactParams& params() const { return params_; }
  const NeighborList& neighbor_list() const { return neighbors_; }

  // Local damping coefficient lambda in [0, 1) of the kicks (integrator.hpp); 0: Newton's
  // equations as they are.
  void set_local_damping(double lambda) { local_damping_ = lambda; }
  double local_damping() const { return local_damping_; }

  // Which loop evaluates the pairs (pair_forces.hpp); the best the build has by default.
  void set_pair_loop(PairLoop loop) { pair_loop_ = loop; }

  // Replaces the contact history (restart); the next evaluation rebuilds the list around it.
  void set_contacts(const ContactSnapshot& contacts);

  // Forces at the current configuration with the velocities as they are, nothing moved. The
  // history advances by the relative displacements `velocity * increment_dt` (0: unchanged);
  // used to start a run and to test the contact law under prescribed kinematics.
  StepTotals evaluate(const PeriodicCell& cell, double increment_dt = 0.0);

  // One velocity-Verlet step of length dt. `mid` holds the mid-step lengths and strain rates of
  // the cell, `after` its lengths at the end of the step.
  StepTotals step(double dt, const PeriodicCell& mid, const PeriodicCell& after);

  // step() of several samples at once, their kernels in shared launches (batched_launch.hpp):
  // each sample's state and totals are bitwise those of its own step(), whatever the batch (a
  // neighbor rebuild is still one sample's own). step() is the batch of one.
  static void step_together(std::vector<StepRequest>& requests);

  // The cell re-mapped from tilt t to t - k L1 (the same images: host/dynamics/simulation.cpp):
  // each disk's reduced x becomes s_x + k s_y, folded. The next step rebuilds the neighbor list,
  // carrying every pair's history (its nearest image is the same pair of disks).
  void shift_images(int k);

  // The balance of the static forces at the last evaluation (static_balance.hpp).
  StaticBalance static_balance() const { return cohdem::static_balance(particles_, contacts_); }

 private:
  // The forces at the end of the step (cell `cell`, strain rates of `mid`) and, with `kick`, the
  // second half-kick, of each sample of a batch.
  struct ForceRequest {
    DemCore* core;
    double dt;
    PeriodicCell cell, mid;
    double max_displacement;
    StepTotals* totals;
    std::exception_ptr* error;
  };
  static void forces_and_kick(const std::vector<ForceRequest>& requests, bool kick);
  void rebuild_if_needed(double max_displacement, const PeriodicCell& cell);
  StepTotals read_totals() const;
  void ensure_partials();

  ContactParams params_;
  Particles particles_;
  Contacts contacts_;
  NeighborList neighbors_;
  PartialsView pair_partials_, particle_partials_;
  bool list_valid_ = false;
  double local_damping_ = 0.0;
  PairLoop pair_loop_ = PairLoop::kBest;
};

}  // namespace cohdem
