#pragma once
// Triangulation of the Picture's primitives: thick segments with round caps, arrows, disk fills
// and outlines, as triangle lists with a colour per vertex.
#include <vector>

#include "render/picture.hpp"

namespace cohdem::render {

struct Vertex {
  float x, y, r, g, b, a;
};

class TriangleList {
 public:
  // `pixel`: the size of one pixel in these coordinates (sets widths and circle resolution);
  // `origin`: subtracted from every point, so that float keeps the precision of the window.
  TriangleList(double pixel, double origin_x, double origin_y) : pixel_(pixel), ox_(origin_x), oy_(origin_y) {}

  void disk(const Disk& d);
  void segment(const Segment& s);
  const std::vector<Vertex>& vertices() const { return v_; }

 private:
  void triangle(double ax, double ay, double bx, double by, double cx, double cy, const Color& c);
  void fan(double x, double y, double radius, double from, double to, int pieces, const Color& c);
  void ring(double x, double y, double inner, double outer, const Color& c);
  int pieces_for(double radius) const;

  double pixel_, ox_, oy_;
  std::vector<Vertex> v_;
};

}  // namespace cohdem::render
