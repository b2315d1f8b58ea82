#pragma once
// The per-pair fields that leave the device, declared once. Each row is one device array of
// Contacts and one column of ContactSnapshot:
//   FIELD(accessor, type, column, unit, flags)
// `accessor` names the Contacts accessor and View, `column` the ContactSnapshot member and its
// HDF5 dataset in the run file; the unit is that of the scene's values (SCENES.md, "Units");
// flags are FieldFlag (field_column.hpp). The rows' order is the order of the datasets in a
// state of the run file and of the watchdog's search.
//
// Every list of these fields is an expansion of this table: the Views and accessors and
// PairColumns (contacts.hpp), their allocation (contacts.cpp), the snapshot's columns and
// ContactSnapshot::for_each_column (snapshot.hpp), the host <-> device copies (snapshot.cpp),
// the history carried across rebuilds (neighbor_list.cpp). What iterates over the columns (run
// file, finite watchdog) calls for_each_column. A new field is a new row here, and its line in
// docs/FILE_FORMAT.md. The arrays that never leave the device (dashpots, pair forces and
// torques, the CSR rows) are Contacts' own.
#include "field_column.hpp"

#define COHDEM_PAIR_FIELDS(FIELD)                                                        \
  FIELD(first_index, int, i, "-", kKey)                                                  \
  FIELD(second_index, int, j, "-", kKey)                                                 \
  /* Bit set of ContactState (contact_params.hpp). */                                    \
  FIELD(state, unsigned char, state, "-", kHistory)                                      \
  /* Static F_N = F_N^e + F_N^a, compression positive: the normal dashpot is motion, not \
     balance. An output of the last force evaluation. */                                 \
  FIELD(normal_force, double, normal_force, "force", 0)                                  \
  /* The springs' history: tangential force and rolling moment. */                       \
  FIELD(tangential_force, double, tangential_force, "force", kHistory)                   \
  FIELD(rolling_moment, double, rolling_moment, "force*length", kHistory)                \
  /* Every row ends in a backslash, so that a new last row is one line. */
