#pragma once
// Scenes and samples built in code for the host-layer tests.
#include "host/dynamics/simulation.hpp"
#include "host/protocol/random_sample.hpp"
#include "host/scene/scene.hpp"

namespace cohdem::test {

// A scene from TOML text; the pressure given as in a scene file.
inline Scene scene_of(const std::string& toml) { return parse_scene(toml, "test.toml"); }

// The random sample of a scene, with stress control on at the scene's pressure.
inline Simulation stress_controlled(const Scene& scene) {
  SystemState start = random_sample(scene.grains, scene.sample.n, scene.sample.phi, scene.sample.seed);
  start.pressure = scene.program.pressure;
  Simulation sim(scene, start, false);
  sim.set_cell_control(stress_control_for(scene, scene.program.pressure, start.particles));
  return sim;
}

// A few plain steps, then a relaxation under stress control at the scene's pressure, with the
// scene's local damping (checked every 50 steps): the run the bitwise tests of the stepping
// paths compare.
inline RelaxResult steps_then_relaxation(Simulation& sim, const Scene& scene) {
  sim.set_local_damping(scene.numerics.local_damping, scene.numerics.local_damping_settle_time * scene.inertial_time());
  sim.advance(37);
  return sim.relax(criterion_for(scene, scene.program.pressure, true), scene.program.max_time * scene.inertial_time(),
                   50);
}

}  // namespace cohdem::test
