#include "host/protocol/sample_file.hpp"

#include <fmt/core.h>

#include <cmath>
#include <exception>
#include <filesystem>

#include "host/io/lammps_data_file.hpp"
#include "host/state/state_checks.hpp"
#include "kernels/spatial_order.hpp"

namespace cohdem {

std::string sample_file_path(const Scene& scene) {
  const std::filesystem::path from(scene.sample.from);
  if (from.is_absolute() || scene.source.empty()) return from.string();
  return (std::filesystem::path(scene.source).parent_path() / from).string();
}

SystemState sample_from_file(const Scene& scene) {
  const std::string path = sample_file_path(scene);
  const auto refuse = [&](const std::string& what) {
    return SceneError(fmt::format("scene {}: sample.from = \"{}\": {}", scene.source, scene.sample.from, what));
  };
  LammpsData data;
  try {
    data = read_lammps_data(path);
  } catch (const std::exception& e) {
    throw refuse(e.what());
  }
  const GrainsSpec& g = scene.grains;
  SystemState st;
  ParticleSnapshot p = data.particles;
  for (int k = 0; k < p.size(); ++k) {
    const double d = p.diameter[k];
    // Outside [d_min, d_max] the scene's time step (from the lightest disk) and neighbor cutoff
    // (from the largest) would not hold for the sample.
    if (d < g.d_min || d > g.d_max)
      throw refuse(fmt::format("{}:{}: atom-ID {}: diameter {} is outside [grains.d_min, grains.d_max] = [{}, {}]",
                               path, data.line[k], data.id[k], d, g.d_min, g.d_max));
    p.mass[k] = g.mass_max * (d / g.d_max) * (d / g.d_max);
    p.inertia[k] = p.mass[k] * d * d / 8.0;
    p.vx[k] = p.vy[k] = p.omega[k] = 0.0;
  }
  st.cell.length[0] = data.length[0];
  st.cell.length[1] = data.length[1];
  st.particles = reordered(p, hilbert_order(p, st.cell.length));
  if (const std::string problem = state_problem(st); !problem.empty())
    throw refuse(fmt::format("{}: {}", path, problem));
  // What the scene checks of N for a fluid it draws, the file's sample must satisfy too: a cell
  // twice the neighbor cutoff wide now, and still at the densest packing.
  const double cutoff = scene.neighbor_cutoff();
  if (st.cell.length[0] < 2 * cutoff || st.cell.length[1] < 2 * cutoff)
    throw refuse(
        fmt::format("{}: the box {} x {} is narrower than twice the neighbor cutoff d_max + D0 + skin = {:.4g}", path,
                    st.cell.length[0], st.cell.length[1], cutoff));
  // At the densest packing the disks' area fills 0.9069 of the cell.
  double area = 0.0;
  for (const double d : p.diameter) area += 0.25 * M_PI * d * d;
  if (area / 0.9069 < 4 * cutoff * cutoff)
    throw refuse(
        fmt::format("{}: {} disks, too few for their cell to stay twice the neighbor cutoff d_max + D0 + "
                    "skin = {:.4g} wide at the densest packing (Phi = 0.9069; sample.N >= {} disks of "
                    "these grains)",
                    path, p.size(), cutoff, scene.fewest_disks()));
  return st;
}

}  // namespace cohdem
