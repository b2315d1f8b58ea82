#pragma once
// The stages of one sample, from the hard-disk fluid to the end of its loading program (MODEL.md
// section 6). Each stage ends in one saved state, so a run file's k-th state closes stage k and
// a resumed run starts the next stage from the last state saved.
#include <string>
#include <vector>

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
  double pressure = 0.0;  // imposed P (relax)
  Branch branch = Branch::preparation;
  std::string label;  // e.g. "compression P*=0.01334": branch_name(branch), then the pressure
};

// Every stage of a sample of this type under the scene's program, in order. The program's
// states start at the first relaxation at the program's start pressure.
std::vector<Stage> sample_plan(const Scene& scene, SampleType type);

// Index in the plan of the first state of the loading program (the prepared sample).
int first_program_stage(const std::vector<Stage>& plan);

}  // namespace cohdem
