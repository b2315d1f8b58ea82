#include "render/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace cohdem::render {

void TriangleList::triangle(double ax, double ay, double bx, double by, double cx, double cy, const Color& c) {
  for (const auto& [x, y] : {std::pair{ax, ay}, std::pair{bx, by}, std::pair{cx, cy}})
    v_.push_back({float(x - ox_), float(y - oy_), c.r, c.g, c.b, c.a});
}

// About one edge per 3 pixels of circumference: smooth at any size, cheap for small disks.
int TriangleList::pieces_for(double radius) const {
  return std::clamp(int(std::ceil(2 * M_PI * radius / pixel_ / 3)), 8, 128);
}

void TriangleList::fan(double x, double y, double radius, double from, double to, int pieces, const Color& c) {
  for (int k = 0; k < pieces; ++k) {
    const double a0 = from + (to - from) * k / pieces, a1 = from + (to - from) * (k + 1) / pieces;
    triangle(x, y, x + radius * std::cos(a0), y + radius * std::sin(a0), x + radius * std::cos(a1),
             y + radius * std::sin(a1), c);
  }
}

void TriangleList::ring(double x, double y, double inner, double outer, const Color& c) {
  const int pieces = pieces_for(outer);
  for (int k = 0; k < pieces; ++k) {
    const double a0 = 2 * M_PI * k / pieces, a1 = 2 * M_PI * (k + 1) / pieces;
    const double c0 = std::cos(a0), s0 = std::sin(a0), c1 = std::cos(a1), s1 = std::sin(a1);
    triangle(x + inner * c0, y + inner * s0, x + outer * c0, y + outer * s0, x + outer * c1, y + outer * s1, c);
    triangle(x + inner * c0, y + inner * s0, x + outer * c1, y + outer * s1, x + inner * c1, y + inner * s1, c);
  }
}

void TriangleList::disk(const Disk& d) {
  if (d.fill.a > 0) fan(d.x, d.y, d.radius, 0, 2 * M_PI, pieces_for(d.radius), d.fill);
  if (d.outline_px > 0 && d.outline.a > 0) {
    const double half = 0.5 * d.outline_px * pixel_;
    ring(d.x, d.y, std::max(0.0, d.radius - half), d.radius + half, d.outline);
  }
}

void TriangleList::segment(const Segment& s) {
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0, length = std::hypot(dx, dy);
  const double half = 0.5 * s.width_px * pixel_;
  if (length == 0 || half <= 0) return;
  const double ux = dx / length, uy = dy / length, nx = -uy, ny = ux;
  double ex = s.x1, ey = s.y1;  // end of the band
  if (s.arrow_head) {
    const double head = std::min(length, std::max(4.0 * half, 5.0 * pixel_));
    const double wing = std::max(3.0 * half, 3.0 * pixel_);
    ex = s.x1 - ux * head;
    ey = s.y1 - uy * head;
    triangle(s.x1, s.y1, ex + nx * wing, ey + ny * wing, ex - nx * wing, ey - ny * wing, s.color);
  }
  triangle(s.x0 + nx * half, s.y0 + ny * half, s.x0 - nx * half, s.y0 - ny * half, ex - nx * half, ey - ny * half,
           s.color);
  triangle(s.x0 + nx * half, s.y0 + ny * half, ex - nx * half, ey - ny * half, ex + nx * half, ey + ny * half, s.color);
  // Round caps join the segments of a chain without notches (only where they show: > 2 px).
  if (s.width_px > 2) {
    const double angle = std::atan2(ny, nx);
    const int pieces = std::clamp(int(std::ceil(M_PI * half / pixel_ / 2)), 4, 32);
    fan(s.x0, s.y0, half, angle, angle + M_PI, pieces, s.color);
    if (!s.arrow_head) fan(s.x1, s.y1, half, angle - M_PI, angle, pieces, s.color);
  }
}

}  // namespace cohdem::render
