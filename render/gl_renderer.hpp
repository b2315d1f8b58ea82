#pragma once
// Offscreen rendering of a Picture with OSMesa (core-profile OpenGL 3.3; Mesa's llvmpipe on a
// machine without GPU): triangulated geometry into a multisampled framebuffer, resolved and read
// back as RGBA rows from the top. Labels are composited afterwards (text.hpp).
#include <cstdint>
#include <vector>

#include "render/picture.hpp"

namespace cohdem::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // rows from the top
  std::uint8_t* pixel(int x, int y) { return &rgba[4 * (std::size_t(y) * width + x)]; }
  const std::uint8_t* pixel(int x, int y) const { return &rgba[4 * (std::size_t(y) * width + x)]; }
};

struct RenderOptions {
  int samples = 8;  // multisampling; lowered to what the implementation offers
};

// Throws std::runtime_error with the reason (no OSMesa context, size 0 or above the maximum).
Image render_picture(const Picture& picture, const RenderOptions& options = {});

}  // namespace cohdem::render
