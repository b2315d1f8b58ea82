#pragma once
// Initial states of MODEL.md section 6: the hard-disk fluid, Maxwell velocities, and the cluster
// test of type-2 aggregation.
#include <cstdint>

#include "host/scene/scene.hpp"
#include "host/state/system_state.hpp"

namespace cohdem {

// N disks at solid fraction phi in a square periodic cell, at rest: random sequential addition,
// then `sweeps` hard-disk Monte Carlo sweeps (every disk tried once per sweep, the step adapted
// towards half the moves accepted), so that it is an equilibrium fluid. Throws
// SceneError, naming sample.phi, if random addition cannot reach phi.
SystemState hard_disk_fluid(const GrainsSpec& grains, int n, double phi, std::uint64_t seed, int sweeps);

// Gaussian velocities with zero total momentum and <|v|^2> = v0^2 (mean over the disks); with
// `rotation`, Gaussian angular velocities too, in equipartition (<I omega^2> = m v0^2 / 2), else
// none.
void maxwell_velocities(ParticleSnapshot& particles, double v0, std::uint64_t seed, bool rotation = false);

// Number of clusters of disks connected through interacting pairs (every pair listed in the
// snapshot interacts: h < D0); isolated disks count as clusters of one.
int cluster_count(int n_particles, const ContactSnapshot& contacts);

}  // namespace cohdem
