#pragma once
// The stages of one sample, from the hard-disk fluid to the end of its loading program (MODEL.md
// section 6). Each stage ends in one saved state, so a run file's k-th state closes stage k and
// a resumed run starts the next stage from the last state saved.
#include <string>
#include <vector>

#include "host/dynamics/cell_control.hpp"
#include "host/scene/scene.hpp"
#include "host/state/state_record.hpp"

namespace cohdem {

struct Stage {
  enum class Kind {
    fluid,      // the hard-disk fluid at Phi_I, at rest (or the disks of `[sample] from`)
    aggregate,  // type 2: Maxwell velocities, fixed cell, until one cluster
    relax,      // stress control at `pressure` until equilibrium
  };
  Kind kind = Kind::relax;
  double pressure = 0.0;  // imposed P (relax); on a path the imposed mean stress, stored with the state
  Branch branch = Branch::preparation;
  std::string label;  // e.g. "compression P*=0.01334": branch_name(branch), then the pressure

  // A state of a [path] (stress_path.hpp): `control` names the imposed stresses and held rates
  // (its mass, cap and damping are set when it runs, from the scales at `scale_pressure`, p0).
  bool on_path = false;
  CellControlSettings control;
  double scale_pressure = 0.0;
  double x = 0.0;      // the path's value, units of p0
  double theta = 0.0;  // a probe's direction, degrees
  int from = -1;       // the stage whose state this one starts from; -1: the stage before
  int path_end = -1;   // on a path: the first stage after it, where the plan goes on if this state fails
};

// Every stage of a sample of this type under the scene's program and path, in order. The
// program's states start at the first relaxation at the program's start pressure. A path state
// that fails (no equilibrium within failure_strain or the budget) ends its path: the plan goes on
// at its path_end, and the states of a run file close increasing stages with a gap there.
std::vector<Stage> sample_plan(const Scene& scene, SampleType type);

// Index in the plan of the first state of the loading program (the prepared sample).
int first_program_stage(const std::vector<Stage>& plan);

}  // namespace cohdem
