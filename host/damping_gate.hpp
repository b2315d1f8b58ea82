#pragma once
// Local damping that acts only once the contact network has settled. Damping the grains while
// they rearrange changes which state a frictional, cohesive packing reaches (it stops them where
// they are); once no contact has been made or lost for a while, what is left is the slow ringing
// of a fixed network, and damping it changes the path to that network's equilibrium only. The
// gate reads the contact counts at each equilibrium check: a change closes it again.
namespace cohdem {

class DampingGate {
 public:
  DampingGate() = default;
  // `settle_time` <= 0: damping from the start (no gate).
  DampingGate(double lambda, double settle_time) : lambda_(lambda), settle_time_(settle_time) {}

  // The damping coefficient to use from `time` on, given the contact counts at that time.
  double update(double time, int touching, int interacting) {
    if (settle_time_ <= 0.0) return lambda_;
    if (touching != touching_ || interacting != interacting_) {
      touching_ = touching;
      interacting_ = interacting;
      since_ = time;
    }
    return time - since_ >= settle_time_ ? lambda_ : 0.0;
  }

  // The coefficient before any update: the gate starts closed.
  double initial() const { return settle_time_ <= 0.0 ? lambda_ : 0.0; }

 private:
  double lambda_ = 0.0, settle_time_ = 0.0;
  int touching_ = -1, interacting_ = -1;
  double since_ = 0.0;
};

}  // namespace cohdem
