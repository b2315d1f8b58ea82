#pragma once
// Pictures of states (MODEL.md section 8): the force network, the displacements between two states,
// the force increments of the elastic response. Built from the plain state arrays.
#include <string>
#include <vector>

#include "host/state/moduli_result.hpp"
#include "host/state/system_state.hpp"
#include "render/picture.hpp"

namespace cohdem::pictures {

struct NetworkStyle {
  int width_px = 1600;        // image width; the height follows the cell, plus the legend band
  double max_width_px = 0;    // the thickest segment; 0: 0.4 mean diameters
  double force_scale = 0;     // |F_N| drawn at max_width_px (larger ones too); 0: the largest
  double zero_force = 0;      // |F_N| at or below it counts as zero (blue)
  bool fill_disks = false;    // light fill instead of outlines
  bool distant_blue = false;  // variant: distant attractive pairs in blue
  double magnification = 0;   // displacement arrows: 0 chooses the longest = 2 mean diameters
  std::string title;          // first legend line
};

render::Picture force_network(const SystemState& state, const NetworkStyle& style);

// Arrows from each disk's position in `from` to its position in `to` (magnified), over the
// disks of `from`; the contacts of `from` that are open in `to` in grey.
render::Picture displacement_field(const SystemState& from, const SystemState& to, const NetworkStyle& style);

// The force increments of the elastic response to a pressure increment, only the contacts
// carrying 95% of its energy: red where the compression grows, green where it decreases.
render::Picture force_increments(const SystemState& state, const ModuliResult& moduli, const NetworkStyle& style);

}  // namespace cohdem::pictures
