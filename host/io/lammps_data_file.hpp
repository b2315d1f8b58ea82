#pragma once
// LAMMPS data files of 2D disks (atom_style sphere, orthogonal periodic box): read as an initial
// sample (`[sample] from`) and as the peer benchmark's states, written by `cohdem export
// --lammps-data`. Layout and conventions: docs/EXPORT.md.
#include <string>
#include <vector>

#include "host/io/file_errors.hpp"
#include "host/state/system_state.hpp"

namespace cohdem {

// What a data file holds of its disks, in the order of its Atoms section. `particles` carries
// the reduced positions in [0, 1) of the box, the diameters and, when the file has a Velocities
// section, vx, vy and omega (the z component of the angular velocity); masses and moments of
// inertia are left zero: the file's density column is in `density`, and each reader decides
// what the masses are.
struct LammpsData {
  ParticleSnapshot particles;
  double lo[2] = {0, 0};
  double length[2] = {0, 0};  // xhi - xlo, yhi - ylo
  std::vector<long long> id;
  std::vector<int> line;  // of each atom's Atoms row, for messages
  std::vector<int> type;
  std::vector<double> density;  // LAMMPS's: mass / (4/3 pi r^3), even with `dimension 2`
  bool has_velocities = false;
};

// Throws InputFileError (file_errors.hpp) "PATH:LINE: ..." naming the line and the field for a malformed file:
// a missing or empty box, a tilted (triclinic) box, another atom style, a section other than
// Atoms, Velocities or Masses, a row with missing or non-numeric fields, a non-finite value, a
// diameter or density that is not positive, a position outside the box, a repeated or unknown
// atom id, an atom count that does not match the Atoms section.
LammpsData read_lammps_data(const std::string& path);

// LAMMPS's density of a disk of mass m and diameter d: m / (4/3 pi (d/2)^3), so that `read_data`
// (which computes mass = 4/3 pi r^3 density for atom_style sphere in 2D as in 3D) gets m back.
double lammps_sphere_density(double mass, double diameter);

// The state as a data file: one atom type, atom_style sphere, the box [0, L1] x [0, L2] x
// [-0.5, 0.5], positions L * s, the density column of lammps_sphere_density, and a Velocities
// section with vx, vy (relative to the affine flow, as stored) and omega as the z component.
// `title` is the file's first line. Writes to PATH.tmp and renames it into place; throws
// OutputError naming the path when it cannot.
void write_lammps_data(const std::string& path, const SystemState& state, const std::string& title);

}  // namespace cohdem
