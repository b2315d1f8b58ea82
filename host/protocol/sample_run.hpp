#pragma once
// One sample through its plan (loading_program.hpp), every stage's final state appended to the
// sample's run file as it is reached. Resumes a run file left behind: the next stage starts
// from its last state, exactly as the uninterrupted run does (each stage starts from the state
// the previous one saved, in memory or read back: the same bits).
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "host/protocol/loading_program.hpp"
#include "host/protocol/state_observer.hpp"
#include "host/scene/scene.hpp"

namespace cohdem {

class Lockstep;

struct SampleId {
  SampleType type = SampleType::type1;
  std::uint64_t seed = 1;
};

// OUTPUT_DIRECTORY/TYPE_sSEED.h5
std::string sample_file(const Scene& scene, const SampleId& id);

struct StageProgress {
  int stage = 0, stages = 0;
  const Stage* info = nullptr;
  double time = 0;      // simulated time in the stage, units of T0
  double pressure = 0;  // measured mean stress (relax), absolute
  double phi = 0, kinetic_per_grain = 0, max_force = 0;
  int clusters = -1;            // aggregation only
  // Wall seconds in the stage, and to the end of its budget at the pace so far (at most left):
  // a bound, not an estimate (remaining_estimate.hpp estimates).
  double elapsed = 0, budget_left = 0;
};

struct SampleCallbacks {
  std::function<void(const StageProgress&)> progress;
  std::function<void(const Stage&, const StateRecord&)> stage_done;
  // A run file's saved states checked and a stage left to run: the run goes on after state
  // `saved - 1`.
  std::function<void(int saved)> resumed;
  double progress_seconds = 5.0;
  StateObservers observers;  // per-state and per-sample work beside the run, in order
  // The batch this sample is stepped in, when run_sample runs as one of its jobs; nullptr: alone.
  Lockstep* lockstep = nullptr;
};

struct SampleOutcome {
  bool complete = false;  // every stage done
  bool failed = false;    // stopped at a stage that missed its goal (on_failure = "stop")
  int states = 0;         // states in the run file
  std::string message;
  // Wall time of the stages run by this call: preparation (up to the prepared sample excluded),
  // loading program, and writing the run file.
  double preparation_seconds = 0, program_seconds = 0, output_seconds = 0;
  // Wall time of each observer (StateObserver::name), in the order of the observers.
  std::vector<std::pair<std::string, double>> observer_seconds;
};

// Throws std::runtime_error for a run file written by another scene or unreadable, SceneError
// when the preparation cannot use the scene (random insertion stalls), NumericalFailure
// (finite_watchdog.hpp) when the dynamics produce a NaN or an infinity. A failed stage writes
// nothing: the run file, created with the sample's first state, keeps the states saved before.
SampleOutcome run_sample(const Scene& scene, const SampleId& id, const SampleCallbacks& callbacks);

}  // namespace cohdem
