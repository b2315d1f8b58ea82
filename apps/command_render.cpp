// `cohdem render RUN.h5 -o OUT.png`: pictures of saved states (force network, displacements to
// the next state, force increments of the elastic response), rendered offscreen.
#include <fmt/core.h>

#include <memory>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "exit_status.hpp"
#include "host/pictures/state_picture.hpp"

namespace cohdem::app {
namespace {

struct RenderOptionsCli {
  std::string file, output;
  int state = -1;    // the last state when negative
  bool all = false;  // every state, OUT_NNNNN.png
  std::string kind = "network";
  int width = 1600;
  double max_width = 0, force_scale = 0, magnification = 0;  // 0: chosen from the state
  bool fill = false, distant_blue = false;
  int samples = 8;
};

// Throws BadInput for a state the run file does not hold (or cannot draw as asked); the rest is
// mapped by exit_status.hpp (an unreadable run file, a picture that cannot be written).
int render_command(const RenderOptionsCli& o) {
  const Scene scene = parse_scene(RunFile::scene_text(o.file), o.file + " (stored scene)");
  const int n = RunFile::state_count(o.file);
  if (n == 0) throw BadInput(o.file + ": the file holds no state");
  PictureRequest request;
  request.kind = o.kind == "displacements" ? PictureKind::displacements
                 : o.kind == "increments"  ? PictureKind::increments
                                           : PictureKind::network;
  std::vector<int> states;
  if (o.all) {
    for (int k = 0; k < n - (request.kind == PictureKind::displacements ? 1 : 0); ++k) states.push_back(k);
  } else {
    const int k = o.state >= 0 ? o.state : n - 1;
    if (k >= n) throw BadInput(fmt::format("{}: --state {} out of range (valid: 0 to {})", o.file, k, n - 1));
    if (request.kind == PictureKind::displacements && k == n - 1)
      throw BadInput(fmt::format("{}: --state {} is the last one: no next state to show displacements to", o.file, k));
    states.push_back(k);
  }
  request.style.width_px = o.width;
  request.style.max_width_px = o.max_width;
  request.style.force_scale = o.force_scale;
  request.style.fill_disks = o.fill;
  request.style.distant_blue = o.distant_blue;
  request.style.magnification = o.magnification;
  request.samples = o.samples;
  for (int k : states) {
    if (request.kind == PictureKind::increments && !RunFile::has_moduli(o.file, k)) {
      if (!o.all) throw BadInput(fmt::format("{}: state {} has no moduli (run `cohdem moduli` on it)", o.file, k));
      continue;
    }
    const std::string png = o.all ? numbered_picture(o.output, k) : o.output;
    const double seconds = write_state_picture(o.file, scene, k, request, png);
    fmt::print("{}: state {} rendered in {:.3f} s\n", png, k, seconds);
  }
  return kExitSuccess;
}

}  // namespace

Subcommand add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptionsCli>();
  CLI::App* cmd = app.add_subcommand("render", "draw saved states offscreen as PNG (docs/MODEL.md section 8)");
  cmd->add_option("file", o->file, "run file (HDF5)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "PNG file (with --all: OUT_NNNNN.png)")->required()->check(file_to_write());
  CLI::Option* state = cmd->add_option("--state", o->state, "state index (default: the last)")->check(whole_index());
  cmd->add_flag("--all", o->all, "every state, as a numbered sequence")->excludes(state);
  cmd->add_option("--kind", o->kind,
                  "network (forces), displacements (to the next state), increments "
                  "(elastic response, needs cohdem moduli)")
      ->capture_default_str()
      ->check(CLI::IsMember({"network", "displacements", "increments"}));
  cmd->add_option("--width", o->width, "image width in pixels (the height follows the cell)")
      ->capture_default_str()
      ->check(whole_in(1, 16384));
  cmd->add_option("--force-scale", o->force_scale,
                  "|F_N| drawn at the widest segment, fixed across a sequence (default: the largest)")
      ->check(finite_positive());
  cmd->add_option("--max-width", o->max_width, "widest segment in pixels (default: 0.4 mean diameters)")
      ->check(finite_positive());
  cmd->add_option("--magnification", o->magnification, "displacement arrows (default: longest = 2 diameters)")
      ->check(finite_positive());
  cmd->add_flag("--fill", o->fill, "disks lightly filled instead of outlined");
  cmd->add_flag("--distant-blue", o->distant_blue, "distant attractive pairs in blue");
  cmd->add_option("--samples", o->samples, "multisampling (antialiasing) samples")
      ->capture_default_str()
      ->check(whole_in(1, 32));
  return {cmd, [o] { return render_command(*o); }};
}

}  // namespace cohdem::app
