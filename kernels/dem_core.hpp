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
#include "step_totals.hpp"
#include "team_lists.hpp"

namespace cohdem {

class DemCore;
struct TeamRequest;

// One sample's step in a batch (DemCore::step_together): the arguments of DemCore::step, and the
// totals it returns.
struct StepRequest {
  DemCore* core = nullptr;
  double dt = 0.0;
  PeriodicCell mid, after;
  StepTotals totals;
  // Set when the first half-kick and drift of this step were done already (by the team path,
  // which hands a step over where the neighbor list must be rebuilt: team_steps.hpp), with the
  // largest displacement since the last build they found.
  bool drifted = false;
  double max_displacement = 0.0;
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

  // Several steps of each sample, a team of threads per sample in one launch (team_steps.hpp):
  // the states and totals bitwise those of as many step() calls with the cell control of each
  // request, on CPU backends.
  static void step_in_teams(std::vector<TeamRequest>& requests);
  // Whether the neighbor list is built: the team path steps only from a built list.
  bool list_valid() const { return list_valid_; }
  // Whether the team path rebuilds the neighbor list inside the team (team_rebuild.hpp; on by
  // default), and the room it keeps for pairs, a factor of the list's count (at least 1; 1.25
  // by default): a build with more pairs hands its step back to the host. Neither changes a result.
  void set_team_builds(bool on) { team_builds_ = on; }
  void set_team_list_headroom(double factor) { team_list_headroom_ = factor < 1.0 ? 1.0 : factor; }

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
  template <class Law>
  friend struct TeamLaunch;
  void ensure_partials();
  // The list the team path built last, list k of team_lists_ with `pairs` pairs, built at `cell`,
  // as the sample's own.
  void adopt_team_list(int k, int pairs, const PeriodicCell& cell);

  ContactParams params_;
  Particles particles_;
  Contacts contacts_;
  NeighborList neighbors_;
  PartialsView pair_partials_, particle_partials_;
  bool list_valid_ = false;
  double local_damping_ = 0.0;
  PairLoop pair_loop_ = PairLoop::kBest;
  TeamLists team_lists_;
  bool team_builds_ = true;
  double team_list_headroom_ = kTeamListHeadroom;
};

}  // namespace cohdem
