#pragma once
// Verlet list with a skin, built from a cell list in the deformable periodic cell. The list holds
// every pair whose gap is below the interaction range plus the skin; it is rebuilt when the
// largest displacement since the last build, plus the growth of separations due to the cell's own
// strain, could have brought a pair from outside the list into range.
#include <stdexcept>

#include "contacts.hpp"
#include "particles.hpp"
#include "periodic_cell.hpp"
#include "serial_shared.hpp"

namespace cohdem {

// The cell became narrower than twice the neighbor cutoff, where the nearest-image convention
// would miss pairs: thrown by NeighborList::build.
class CellTooSmall : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NeighborSettings {
  double range = 0.0;  // interaction range beyond contact (D0 with adhesion, else 0)
  double skin = 0.1;   // extra gap kept in the list
  double d_max = 1.0;  // largest diameter
};

class NeighborList {
 public:
  explicit NeighborList(NeighborSettings settings = {}) : settings_(settings) {}
  const NeighborSettings& settings() const { return settings_; }

  // Builds the pair list of `particles` into `out`, carrying the tangential force and rolling
  // moment of pairs already present in `previous` (which may be empty). Throws CellTooSmall when
  // the cell is too small for the nearest-image convention.
  void build(const Particles& particles, const PeriodicCell& cell, const Contacts& previous, Contacts& out);

  // Reference positions and cell lengths of the last build.
  Vec2View reference_position() const { return s_ref_; }
  const PeriodicCell& reference_cell() const { return cell_ref_; }

  // True when the list may be missing a pair: 2 max_displacement + strain * cutoff > skin
  // (rebuild_needed), or when it was never built.
  bool needs_rebuild(double max_displacement, const PeriodicCell& cell) const;
  // The largest listed distance between centers: the largest diameter, the range and the skin.
  double cutoff() const { return settings_.d_max + settings_.range + settings_.skin; }
  // The largest listed gap between surfaces: the range and the skin.
  double reach() const { return settings_.range + settings_.skin; }

  int builds() const { return builds_; }
  // A build done elsewhere (the team path's, team_rebuild.hpp) at `cell`, which reset the
  // reference positions in place.
  void note_build(const PeriodicCell& cell) {
    cell_ref_ = cell;
    ++builds_;
  }

 private:
  NeighborSettings settings_;
  Vec2View s_ref_;
  PeriodicCell cell_ref_;
  IndexView bin_offset_, bin_particles_, bin_of_;
  int builds_ = 0;
};

// Whether pairs may have come into range since the build at `reference`: twice the largest
// displacement since then, plus the separations' growth by the cell's strain over the cutoff,
// exceeds the skin. Shared by both stepping paths (serial_shared.hpp).
COHDEM_SERIAL bool rebuild_needed(double max_displacement, const PeriodicCell& cell, const PeriodicCell& reference,
                                  double cutoff, double skin);

// Reference implementation for tests: all pairs i < j with gap below range + skin, sorted.
void build_pairs_brute_force(const Particles& particles, const PeriodicCell& cell, double cutoff_gap, Contacts& out);

}  // namespace cohdem

#if defined(COHDEM_SERIAL_INLINE)
#include "rebuild_test.hpp"
#endif
