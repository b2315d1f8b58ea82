#pragma once
// The renderer's own scene description: primitives in world coordinates (a rectangular window,
// y up) plus an overlay in pixels (legends), independent of the simulation classes.
#include <string>
#include <vector>

namespace cohdem::render {

struct Color {
  float r = 0, g = 0, b = 0, a = 1;
};

struct Disk {
  double x = 0, y = 0, radius = 0.5;
  Color fill{1, 1, 1, 0};  // alpha 0: no fill
  Color outline{0, 0, 0, 1};
  double outline_px = 1.0;  // outline width in pixels (0: none)
};

// A straight band between two points, `width_px` pixels wide (thickness as geometry, not GL
// lines); with `arrow_head`, it ends in a head at (x1, y1).
struct Segment {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width_px = 1.0;
  Color color;
  bool arrow_head = false;
};

// Text in pixels from the top-left corner of the image, baseline at y.
struct Label {
  double x = 0, y = 0;
  double size_px = 14;
  std::string text;
  Color color;
};

struct Picture {
  int width = 1024, height = 1024;  // pixels
  Color background{1, 1, 1, 1};
  // World window drawn into the pixel rectangle `viewport` (x, y from the top-left, w, h); world
  // geometry is clipped to it.
  double world[4] = {0, 0, 1, 1};  // x0, y0, x1, y1
  int viewport[4] = {0, 0, 1024, 1024};
  std::vector<Disk> disks;        // drawn first
  std::vector<Segment> segments;  // then, in order (later ones on top)
  std::vector<Segment> overlay;   // pixel coordinates from the top-left, after the world
  std::vector<Label> labels;      // last
};

}  // namespace cohdem::render
