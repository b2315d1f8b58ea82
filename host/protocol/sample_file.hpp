#pragma once
// `[sample] from`: the initial sample read from a LAMMPS data file (host/io/lammps_data_file.hpp)
// in place of the hard-disk fluid (docs/SCENES.md).
#include <string>

#include "host/scene/scene.hpp"
#include "host/state/system_state.hpp"

namespace cohdem {

// The data file of the scene's `sample.from`, a relative path taken from the scene file's folder.
std::string sample_file_path(const Scene& scene);

// The disks of that file at rest in its box: positions and diameters from the file, masses and
// moments of inertia from [grains] (m (d/a)^2, m d^2 / 8) like every sample of the scene, stored
// along the Hilbert curve like the fluid. The file's atom IDs, types, density column and
// velocities are not used. Throws SceneError naming sample.from, the file and the line or atom
// for a file that does not read, a diameter outside [grains.d_min, grains.d_max], or a state
// that fails its checks (host/state/state_checks.hpp).
SystemState sample_from_file(const Scene& scene);

}  // namespace cohdem
