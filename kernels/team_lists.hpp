#pragma once
// Storage of the team path's own neighbor builds (team_rebuild.hpp): two pair lists of a
// capacity, built in turn, each carrying the history of the one before, and the bins and counts
// of a build. A sample's list stays the Contacts of its exact size that every other reader
// expects: after a launch in which its team built, the last list built is copied into one
// (copy_list_prefix).
#include "chunk_sums.hpp"
#include "contacts.hpp"

namespace cohdem {

// One list's arrays, as a build inside a team reads and writes them.
struct ListArrays {
  PairColumns columns;
  IndexView first_offset, second_offset, second_pairs;
  int size = 0;  // pairs listed
};
ListArrays list_arrays(const Contacts& contacts);

// A build's scratch: each disk's bin, the bins' counts, offsets and disks, the counts of the
// first- and second-index rows.
struct BuildScratch {
  IndexView bin_of, bin_count, bin_offset, bin_particles, first_count, second_count;
};

// The room kept by default: a quarter more pairs than the list's.
constexpr double kTeamListHeadroom = 1.25;

class TeamLists {
 public:
  // Room for `pairs` pairs among `n_particles` disks, with `headroom` (a factor, at least 1) to
  // spare for the pairs a build may add: reallocated only when the room is short of `pairs`.
  void ensure(int n_particles, int pairs, double headroom);
  int capacity() const { return capacity_; }
  int bin_capacity() const { return bin_capacity_; }
  Contacts& list(int k) { return lists_[k]; }

  // A build's scratch, and the pair partials of a capacity's chunks.
  BuildScratch scratch;
  PartialsView pair_partials;

 private:
  Contacts lists_[2];
  int n_particles_ = -1, capacity_ = -1, bin_capacity_ = 0;
};

// `to` becomes a list of its exact size holding the first `pairs` pairs of `from` (all of their
// arrays: keys, history, constants, the last evaluation's forces).
void copy_list_prefix(const Contacts& from, int pairs, Contacts& to);

}  // namespace cohdem
