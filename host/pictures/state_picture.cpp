#include "host/pictures/state_picture.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "host/elastic/state_moduli.hpp"
#include "host/io/file_errors.hpp"
#include "render/gl_renderer.hpp"
#include "render/png_writer.hpp"

namespace cohdem {

std::string numbered_picture(const std::string& path, int index) {
  std::filesystem::path p(path);
  p.replace_extension();
  return fmt::format("{}_{:05d}.png", p.string(), index);
}

double write_state_picture(const std::string& run_file, const Scene& scene, int index, PictureRequest request,
                           const std::string& png) {
  return write_state_picture(run_file, scene, index, RunFile::read_state(run_file, index), request, png);
}

double write_state_picture(const std::string& run_file, const Scene& scene, int index, const StateRecord& r,
                           PictureRequest request, const std::string& png) {
  if (is_sheared(r.state.cell))
    throw InputFileError(fmt::format("{}: state {} ({}) has a sheared cell (tilt {:.4g}): pictures of a sheared "
                                     "cell are not drawn yet",
                                     run_file, index, r.label, r.state.cell.tilt));
  pictures::NetworkStyle& style = request.style;
  if (style.zero_force == 0) style.zero_force = scene.zero_force(r.state.pressure);
  const double p_star = scene.reduced_pressure(r.state.pressure);
  if (style.title.empty())
    style.title = fmt::format("{} state {}: {}    N = {}    {} = {:.4g}    Phi = {:.4f}",
                              std::filesystem::path(run_file).stem().string(), index, r.label, r.state.particles.size(),
                              scene.pressure_name(), p_star, r.summary.phi);
  const auto t0 = std::chrono::steady_clock::now();
  render::Picture picture;
  switch (request.kind) {
    case PictureKind::network: picture = pictures::force_network(r.state, style); break;
    case PictureKind::displacements: {
      const int n = RunFile::state_count(run_file);
      if (index + 1 >= n)
        throw std::out_of_range(
            fmt::format("{}: state {} is the last one: no next state to show displacements to", run_file, index));
      picture = pictures::displacement_field(r.state, RunFile::read_state(run_file, index + 1).state, style);
      break;
    }
    case PictureKind::increments: {
      const ModuliResult moduli = RunFile::read_moduli(run_file, index);
      // An unstable state has no elastic response: a picture this file cannot give.
      if (!moduli.stable)
        throw InputFileError(fmt::format("{}: state {} is unstable ({}): no elastic response to draw", run_file, index,
                                         moduli.failed_dof));
      picture = pictures::force_increments(r.state, moduli, style);
      break;
    }
  }
  render::RenderOptions options;
  options.samples = request.samples;
  const render::Image image = render::render_picture(picture, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  try {
    render::write_png(png, image,
                      {{"Software", "cohdem"},
                       {"Title", style.title},
                       {"Source", fmt::format("{} state {}", run_file, index)},
                       {"N", std::to_string(r.state.particles.size())},
                       {scene.pressure_name(), fmt::format("{:.6g}", p_star)},
                       {"Phi", fmt::format("{:.6f}", r.summary.phi)}});
  } catch (const std::runtime_error& e) {  // the render layer knows no error type of the host
    throw OutputError(e.what());
  }
  return seconds;
}

}  // namespace cohdem
