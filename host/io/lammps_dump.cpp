#include "host/io/lammps_dump.hpp"

#include <fmt/core.h>

#include "host/io/file_errors.hpp"
#include "host/io/run_file.hpp"
#include "host/io/text_output.hpp"

namespace cohdem {

void write_lammps_dump(const std::string& run_path, const std::string& dump_path) {
  const int states = RunFile::state_count(run_path);
  TextOutput(dump_path).write([&](std::FILE* f) {
    for (int k = 0; k < states; ++k) {
      const StateRecord r = RunFile::read_state(run_path, k);
      if (is_sheared(r.state.cell))
        throw InputFileError(fmt::format("{}: state {} ({}) has a sheared cell (tilt {:.4g}): the LAMMPS dump of a "
                                         "sheared (triclinic) cell is not written yet",
                                         run_path, k, r.label, r.state.cell.tilt));
      const ParticleSnapshot& p = r.state.particles;
      const double l1 = r.state.cell.length[0], l2 = r.state.cell.length[1];
      // ITEM: TIME is what `dump_modify time yes` writes; OVITO reads it as the frame's Time.
      fmt::print(f, "ITEM: TIME\n{:.17g}\nITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n", r.state.time, r.state.step,
                 p.size());
      fmt::print(f, "ITEM: BOX BOUNDS pp pp pp\n0 {:.17g}\n0 {:.17g}\n-0.5 0.5\n", l1, l2);
      // Column names OVITO maps to its particle properties (Position, Radius, Velocity, Force,
      // Angular Velocity, Torque, Mass).
      fmt::print(f, "ITEM: ATOMS id type x y z radius vx vy vz fx fy fz omegaz tqz mass\n");
      for (int q = 0; q < p.size(); ++q)
        fmt::print(f, "{} 1 {:.17g} {:.17g} 0 {:.17g} {:.17g} {:.17g} 0 {:.17g} {:.17g} 0 {:.17g} {:.17g} {:.17g}\n",
                   q + 1, l1 * p.sx[q], l2 * p.sy[q], 0.5 * p.diameter[q], p.vx[q], p.vy[q], p.fx[q], p.fy[q],
                   p.omega[q], p.torque[q], p.mass[q]);
    }
  });
}

}  // namespace cohdem
