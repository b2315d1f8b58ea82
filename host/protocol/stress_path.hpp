#pragma once
// The stages of a [path] (host/scene/path_spec.hpp): the imposed stresses of each state along
// the path, appended to a sample's plan after the isotropic program.
#include <vector>

#include "host/protocol/loading_program.hpp"

namespace cohdem {

// The cell's control at value x of the path (units of p0): sigma_11 and sigma_22 imposed with the
// cell held rectangular, or, for simple shear, L1 held with sigma_22 and sigma_12 imposed.
// `theta` (degrees) is a probe's direction.
CellControlSettings path_control(const PathSpec& path, double p0, double x, double theta);

// Appends the path's stages to `plan`, whose last stage is the path's start state at the
// isotropic stress p0 > 0. Each stage carries its imposed stresses (Stage::control), p0 as its
// scale and the stage where the plan goes on if it fails: the end of the path, or of the probe
// direction (each direction starts again from the start state).
void append_path_stages(const Scene& scene, double p0, std::vector<Stage>& plan);

}  // namespace cohdem
