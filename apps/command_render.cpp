// `cohdem render RUN.h5 -o OUT.png`: pictures of saved states (force network, displacements to
// the next state, force increments of the elastic response), rendered offscreen.
#include <fmt/core.h>

#include <exception>

#include "commands.hpp"
#include "host/pictures/state_picture.hpp"

namespace cohdem::app {

int render_command(const RenderOptionsCli& o) {
  try {
    if (o.output.empty()) throw std::invalid_argument("render: give the picture's file with -o OUT.png");
    const Scene scene = parse_scene(RunFile::scene_text(o.file), o.file + " (stored scene)");
    const int n = RunFile::state_count(o.file);
    if (n == 0) throw std::out_of_range(o.file + ": the file holds no state");
    std::vector<int> states;
    if (o.all) {
      for (int k = 0; k < n - (o.kind == "displacements" ? 1 : 0); ++k) states.push_back(k);
    } else {
      const int k = o.state >= 0 ? o.state : n - 1;
      if (k >= n) throw std::out_of_range(fmt::format("{}: --state {} out of range (valid: 0 to {})", o.file, k, n - 1));
      states.push_back(k);
    }
    PictureRequest request;
    request.kind = o.kind == "displacements" ? PictureKind::displacements
                   : o.kind == "increments"  ? PictureKind::increments
                                             : PictureKind::network;
    request.style.width_px = o.width;
    request.style.max_width_px = o.max_width;
    request.style.force_scale = o.force_scale;
    request.style.fill_disks = o.fill;
    request.style.distant_blue = o.distant_blue;
    request.style.magnification = o.magnification;
    request.samples = o.samples;
    for (int k : states) {
      if (request.kind == PictureKind::increments && !RunFile::has_moduli(o.file, k)) {
        if (!o.all) throw std::runtime_error(fmt::format("{}: state {} has no moduli (run `cohdem moduli` on it)", o.file, k));
        continue;
      }
      const std::string png = o.all ? numbered_picture(o.output, k) : o.output;
      const double seconds = write_state_picture(o.file, scene, k, request, png);
      fmt::print("{}: state {} rendered in {:.3f} s\n", png, k, seconds);
    }
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "cohdem: {}\n", e.what());
    return 2;
  }
}

}  // namespace cohdem::app
