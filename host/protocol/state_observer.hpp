#pragma once
// Work done on each saved state and on each finished sample beside the run itself (moduli,
// pictures, analysis, plots): the sample runner calls the observers it is given, in order, and
// knows nothing of what they compute. apps/state_observers.hpp wires a scene's observers.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "host/protocol/loading_program.hpp"
#include "host/scene/scene.hpp"
#include "host/state/moduli_result.hpp"
#include "host/state/state_record.hpp"

namespace cohdem {

// A state as the runner saves it: state `index` of `run_file`, closing `stage` of the plan.
struct SavedState {
  const Scene& scene;
  const std::string& run_file;
  int index;
  const Stage& stage;
  const StateRecord& record;
};

// What observers attach to a state before it is written: stored with it in the same crash-safe
// rewrite of the run file, so a state is never saved without them.
struct StateAttachments {
  std::optional<ModuliResult> moduli;
};

class StateObserver {
 public:
  virtual ~StateObserver() = default;
  // Names the observer's line in the sample's wall-time report ("moduli", "pictures", ...).
  virtual std::string name() const = 0;
  // Before the state is written.
  virtual void before_save(const SavedState&, StateAttachments&) {}
  // Once it is written.
  virtual void after_save(const SavedState&) {}
  // Once every stage of the sample is saved. Returns "" or a message on what failed, which the
  // runner reports without failing the sample (the states are saved).
  virtual std::string sample_complete(const Scene&, const std::string& /*run_file*/) { return ""; }
};

using StateObservers = std::vector<std::shared_ptr<StateObserver>>;

}  // namespace cohdem
