#pragma once
// The observers a scene asks for, wired into the sample runner by `cohdem run` (and by the tests
// that run whole samples): [program] moduli, [output] render, [analysis] at_end.
#include "host/protocol/state_observer.hpp"

namespace cohdem {

StateObservers scene_observers(const Scene& scene);

}  // namespace cohdem
