#pragma once
// The team path: a team of threads per sample (a thread block on a GPU, one or two threads on a
// CPU), each team stepping its own sample through many steps inside one launch, with team
// barriers between the phases of a step. Each step is the device-wide path's (DemCore::step
// with the cell control of host/dynamics/cell_control.hpp): the same kernels' chunk bodies over
// the same chunks, the chunk partials combined in the same order (step_totals.hpp), the cell
// moved and the rebuild tested by the same functions (serial_shared.hpp). So a sample's states
// are bitwise those of the device-wide path on CPU backends, for any team size and any number
// of samples in the launch (tests/test_team_steps.cpp).
//
// A step whose drift calls for a neighbor rebuild rebuilds the list inside the team
// (team_rebuild.hpp), into storage of the sample's with room to spare (team_lists.hpp). What a
// team cannot do, it hands back: a build that would overflow that room or finds the cell too
// small stops there (the host rebuilds and finishes that step on the device-wide path), and so
// does a step whose totals, cell or stress are not finite (the host's watchdog names the fault).
//
// The samples of a launch are read from one device table of per-sample descriptors (their
// kernels' Views, cell, control): no cap on their number, and nothing per sample travels in the
// launch's functor (on a GPU the functor lives in the small constant memory).
#include "cell_motion.hpp"
#include "step_totals.hpp"

namespace cohdem {

class DemCore;
struct StepRequest;

// Why a team handed its sample back.
enum class TeamStop : int {
  kSteps,      // the steps asked for are done
  kRebuild,    // the step under way drifted and needs a neighbor rebuild the team cannot do (finish
               // it on the host)
  kNonFinite,  // the last step's totals, cell or stress hold a NaN or an infinity
};

// One sample's steps in a team launch: in, its cell control and state at the start; out, the
// state after the steps done.
struct TeamRequest {
  DemCore* core = nullptr;
  double dt = 0.0;
  int max_steps = 1;
  CellControlSettings control;
  // In and out: the cell, the stress and its response to the rates, the time and step count.
  CellState cell;
  double stress[2][2] = {{0, 0}, {0, 0}};
  StressResponse response;
  double time = 0.0;
  long long step = 0;
  // Out.
  int steps_done = 0;  // complete steps
  TeamStop stop = TeamStop::kSteps;
  StepTotals totals;  // of the last complete step
  // With kRebuild: the step under way, begun and drifted (`cell` is then the cell after its first
  // half-kick, as Simulation::begin_step leaves it), and the largest displacement found.
  PeriodicCell mid, after;
  double max_displacement = 0.0;
  // The neighbor builds done in the team (team_rebuild.hpp), and the cell of the last one; the
  // sample steps on from its list after the launch.
  int list_builds = 0;
  PeriodicCell list_cell;
};

// The device-wide step that finishes the step a team handed back with kRebuild (its drift done):
// give it to DemCore::step_together.
StepRequest finishing_step(const TeamRequest& handed_back);

// Disks per sample up to which the team path is the faster one, for this backend
// (docs/PERFORMANCE.md, "The team path"); larger samples take the device-wide kernels.
int team_path_max_disks();

}  // namespace cohdem
