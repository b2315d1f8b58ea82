#pragma once
// A LAMMPS text dump of a run file's states for OVITO (or any reader of LAMMPS dumps): one frame
// per state, the disks as atoms with their radius, velocity, force and spin. Columns and
// conventions: docs/EXPORT.md.
#include <string>

namespace cohdem {

// Writes every state of the run file at `run_path` as one frame of the dump at `dump_path`.
// Throws DamagedRunFile when the run file cannot be read and OutputError (file_errors.hpp) when
// the dump cannot be written, naming the path.
void write_lammps_dump(const std::string& run_path, const std::string& dump_path);

}  // namespace cohdem
