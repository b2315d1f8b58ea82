#pragma once
// The per-disk fields, declared once. Each row is one device array of Particles:
//   SCALAR(accessor, type, column, unit, flags)                 one value per disk
//   VECTOR(accessor, type, column_x, column_y, unit, flags)     one per axis
// `accessor` names the Particles accessor and View; each `column` names a ParticleSnapshot member
// and its HDF5 dataset in the run file; the unit is that of the scene's values (SCENES.md,
// "Units"); flags are FieldFlag (field_column.hpp). The rows' order is the order of the datasets
// in a state of the run file, of the digest and of the watchdog's search.
//
// Every list of the disks' fields is an expansion of this table: the Views and accessors
// (particles.hpp), their allocation (particles.cpp), the snapshot's columns and
// ParticleSnapshot::for_each_column (snapshot.hpp), the host <-> device copies (snapshot.cpp).
// What iterates over the columns (run file, spatial order, finite watchdog, determinism digest)
// calls for_each_column. A new field is a new row here, and its lines in docs/FILE_FORMAT.md.
#include "field_column.hpp"

#define COHDEM_DISK_FIELDS(SCALAR, VECTOR)                                                   \
  /* Reduced positions s in [0,1)^2; r = diag(L) s. */                                       \
  VECTOR(reduced_position, double, sx, sy, "-", kEvolving)                                   \
  /* Velocities relative to the affine flow of the cell. */                                  \
  VECTOR(velocity, double, vx, vy, "length/time", kEvolving)                                 \
  SCALAR(rotation, double, theta, "rad", kEvolving)                                          \
  SCALAR(angular_velocity, double, omega, "rad/time", kEvolving)                             \
  SCALAR(diameter, double, diameter, "length", 0)                                            \
  SCALAR(mass, double, mass, "mass", 0)                                                      \
  SCALAR(inertia, double, inertia, "mass*length^2", 0)                                       \
  /* Net force and moment of the last force evaluation: static forces plus every dashpot. */ \
  VECTOR(force, double, fx, fy, "force", kEvolving)                                          \
  SCALAR(torque, double, torque, "force*length", kEvolving)                                  \
  /* Every row ends in a backslash, so that a new last row is one line. */
