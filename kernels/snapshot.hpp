#pragma once
// Plain host copies of the particle and contact arrays: the one boundary where data leaves the
// kernels (output, stiffness matrix, analysis, rendering) or enters them (restart, preparation).
// Their columns are the rows of disk_fields.hpp and pair_fields.hpp.
#include <vector>

#include "contacts.hpp"
#include "particles.hpp"

namespace cohdem {

struct ParticleSnapshot {
  // sx, sy, vx, vy, theta, omega, diameter, mass, inertia, fx, fy, torque.
#define COHDEM_DISK_SCALAR(accessor, T, column, unit, flags) std::vector<T> column;
#define COHDEM_DISK_VECTOR(accessor, T, column_x, column_y, unit, flags) std::vector<T> column_x, column_y;
  COHDEM_DISK_FIELDS(COHDEM_DISK_SCALAR, COHDEM_DISK_VECTOR)
#undef COHDEM_DISK_SCALAR
#undef COHDEM_DISK_VECTOR

  int size() const { return int(sx.size()); }
  // Every column n zeros.
  void resize(int n);

  // Calls f(column) for each column, a Column<ParticleSnapshot, T> (field_column.hpp), in the
  // order of the table.
  template <class F>
  static void for_each_column(F&& f);
};

// Interacting pairs only (state != 0), sorted by (i, j).
struct ContactSnapshot {
  // i, j, state, normal_force, tangential_force, rolling_moment.
#define COHDEM_PAIR_COLUMN(accessor, T, column, unit, flags) std::vector<T> column;
  COHDEM_PAIR_FIELDS(COHDEM_PAIR_COLUMN)
#undef COHDEM_PAIR_COLUMN

  int size() const { return int(i.size()); }
  // Appends the pair (i, j) in `state` with every other column zero and returns its index, so
  // that a snapshot built by hand sets only the columns it means and misses none.
  int add_pair(int first, int second, unsigned char bits);

  // Calls f(column) for each column, a Column<ContactSnapshot, T>, in the order of the table.
  template <class F>
  static void for_each_column(F&& f);
};

template <class F>
void ParticleSnapshot::for_each_column(F&& f) {
  using S = ParticleSnapshot;
#define COHDEM_DISK_SCALAR(accessor, T, column, unit, flags) f(Column<S, T>{#column, &S::column, unit, flags});
#define COHDEM_DISK_VECTOR(accessor, T, column_x, column_y, unit, flags) \
  f(Column<S, T>{#column_x, &S::column_x, unit, flags});                 \
  f(Column<S, T>{#column_y, &S::column_y, unit, flags});
  COHDEM_DISK_FIELDS(COHDEM_DISK_SCALAR, COHDEM_DISK_VECTOR)
#undef COHDEM_DISK_SCALAR
#undef COHDEM_DISK_VECTOR
}

template <class F>
void ContactSnapshot::for_each_column(F&& f) {
  using S = ContactSnapshot;
#define COHDEM_PAIR_COLUMN(accessor, T, column, unit, flags) f(Column<S, T>{#column, &S::column, unit, flags});
  COHDEM_PAIR_FIELDS(COHDEM_PAIR_COLUMN)
#undef COHDEM_PAIR_COLUMN
}

// The copies to the device throw std::invalid_argument when a column of the snapshot has another
// length than the first.
ParticleSnapshot copy_to_host(const Particles& particles);
void copy_to_device(const ParticleSnapshot& snapshot, Particles& particles);

ContactSnapshot copy_to_host(const Contacts& contacts);
// Builds a pair list holding exactly the snapshot's pairs and columns (CSR rows included); the
// per-pair outputs that are no column are zero. Used to carry history into the next neighbor build.
void copy_to_device(const ContactSnapshot& snapshot, int n_particles, Contacts& contacts);

}  // namespace cohdem
