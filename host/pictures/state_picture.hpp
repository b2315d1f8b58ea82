#pragma once
// Pictures of saved states under their scene (MODEL.md section 8), written as PNG with the state's
// P*, Phi and N in the text metadata: shared by `cohdem render` and the loading programs.
#include <string>

#include "host/io/run_file.hpp"
#include "host/pictures/network_picture.hpp"
#include "host/scene/scene.hpp"

namespace cohdem {

enum class PictureKind { network, displacements, increments };

struct PictureRequest {
  PictureKind kind = PictureKind::network;
  pictures::NetworkStyle style;  // zero_force and title are filled in when left at their defaults
  int samples = 8;               // multisampling
};

// Renders state `index` of the run file (with the next state for displacements, the stored
// moduli for increments) and writes `png`. Returns the seconds spent rendering (without file
// I/O). Throws DamagedRunFile for a run file it cannot read, InputFileError for a state with no
// elastic response to draw, std::out_of_range for a state the file does not hold (or the last
// one, for displacements) and OutputError when the picture cannot be written (file_errors.hpp).
double write_state_picture(const std::string& run_file, const Scene& scene, int index, PictureRequest request,
                           const std::string& png);
// The same for a state already in memory: `record` is state `index` of `run_file`.
double write_state_picture(const std::string& run_file, const Scene& scene, int index, const StateRecord& record,
                           PictureRequest request, const std::string& png);

// The picture of state `index` in a sequence: OUT.png (or RUN.h5) -> OUT_00012.png (RUN_00012.png).
std::string numbered_picture(const std::string& path, int index);

}  // namespace cohdem
