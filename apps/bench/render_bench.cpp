// `cohdem bench --render`: time to draw the force network of the dense peer states (10976 disks
// and the 3 x 3 tiling, 98784) at a given width: picture building, OSMesa rendering with
// multisampling and read-back, PNG encoding.
#include <fmt/core.h>

#include <chrono>
#include <filesystem>

#include "bench/bench_options.hpp"
#include "bench/peer_states.hpp"
#include "bench/workloads.hpp"
#include "exit_codes.hpp"
#include "host/pictures/network_picture.hpp"
#include "render/gl_renderer.hpp"
#include "render/png_writer.hpp"

namespace cohdem::app {
namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int render_bench(const BenchOptions& o) {
  const ContactParams params = workload_params("A");
  fmt::print("cohdem bench --render: force networks of the dense peer states A, width {} px, 8x multisampling\n",
             o.render_width);
  fmt::print("{:>6} {:>7} {:>11} {:>10} {:>9} {:>9} {:>8} {:>10}\n", "N", "pairs", "image", "picture_s", "render_s",
             "png_s", "total_s", "primitives");
  for (const int size : o.render_sizes) {
    const SystemState st = with_contacts(peer_state_a(o.data_dir, size), params);
    pictures::NetworkStyle style;
    style.width_px = o.render_width;
    style.title = "bench";
    render::render_picture(pictures::force_network(st, style));  // warm-up: context and shaders
    auto t0 = std::chrono::steady_clock::now();
    const render::Picture picture = pictures::force_network(st, style);
    const double picture_s = since(t0);
    t0 = std::chrono::steady_clock::now();
    const render::Image image = render::render_picture(picture);
    const double render_s = since(t0);
    t0 = std::chrono::steady_clock::now();
    const std::string png = (std::filesystem::temp_directory_path() / "cohdem_render_bench.png").string();
    render::write_png(png, image, {});
    const double png_s = since(t0);
    std::filesystem::remove(png);
    fmt::print("{:>6} {:>7} {:>11} {:>10.3f} {:>9.3f} {:>9.3f} {:>8.3f} {:>10}\n", size, st.contacts.size(),
               fmt::format("{}x{}", image.width, image.height), picture_s, render_s, png_s,
               picture_s + render_s + png_s, picture.disks.size() + picture.segments.size());
    std::fflush(stdout);
  }
  return kExitSuccess;
}

}  // namespace cohdem::app
