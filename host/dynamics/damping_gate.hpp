#pragma once
// Local damping that acts only once the contact network has settled. Damping the grains while
// they rearrange changes which state a frictional, cohesive packing reaches (it stops them where
// they are); once the network has held for a while, what is left is the slow ringing of a fixed
// network, and damping it changes the path to that network's equilibrium only. The gate reads
// the counts of contacts and interacting pairs at each equilibrium check. A ringing network
// makes a pair or two flicker across h = 0 or h = D0 for ever (measured: one contact, period
// 0.8 T0, at P* = 13 in the default scene), so counts within a small band of those at the start
// of the quiet period count as unchanged; a larger change closes the gate again.
#include <cstdlib>

namespace cohdem {

class DampingGate {
 public:
  DampingGate() = default;
  // `settle_time` <= 0: damping from the start (no gate). `n_disks` sets the band.
  DampingGate(double lambda, double settle_time, int n_disks)
      : lambda_(lambda), settle_time_(settle_time), band_(2 + n_disks / 1000) {}

  // The damping coefficient to use from `time` on, given the contact counts at that time.
  double update(double time, int touching, int interacting) {
    if (settle_time_ <= 0.0) return lambda_;
    if (std::abs(touching - touching_) + std::abs(interacting - interacting_) > band_) {
      touching_ = touching;
      interacting_ = interacting;
      since_ = time;
    }
    return time - since_ >= settle_time_ ? lambda_ : 0.0;
  }

  // The coefficient before any update: the gate starts closed.
  double initial() const { return settle_time_ <= 0.0 ? lambda_ : 0.0; }

  // Changes of the counts tolerated within a quiet period: 2 + N / 1000.
  int band() const { return band_; }

 private:
  double lambda_ = 0.0, settle_time_ = 0.0;
  int band_ = 2;
  int touching_ = -1000000, interacting_ = -1000000;  // the first update starts the quiet period
  double since_ = 0.0;
};

}  // namespace cohdem
