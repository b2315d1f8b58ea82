#include "host/pictures/network_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "kernels/contact_law.hpp"
#include "kernels/periodic_cell.hpp"
#include "render/text.hpp"

namespace cohdem::pictures {

// The picture description of render/ (render/picture.hpp).
using namespace render;
namespace {

const Color kCompressive{0.84f, 0.10f, 0.11f, 1};
const Color kTensile{0.12f, 0.62f, 0.17f, 1};
const Color kZero{0.16f, 0.32f, 0.90f, 1};
const Color kOpened{0.55f, 0.55f, 0.55f, 1};
const Color kArrow{0.10f, 0.10f, 0.10f, 1};
const Color kOutline{0.55f, 0.55f, 0.58f, 1};
const Color kFill{0.88f, 0.89f, 0.91f, 1};

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g", v);
  return s;
}

// The cell fills the picture's width; a band below it holds the legend.
struct Layout {
  double l[2];
  double text_px, margin, band;
  double mean_diameter_px;
};

Layout layout_of(const SystemState& st, const NetworkStyle& style, Picture& p) {
  if (style.width_px <= 0)
    throw std::invalid_argument("render: image width " + std::to_string(style.width_px) + " is not positive");
  Layout lay{};
  lay.l[0] = st.cell.length[0];
  lay.l[1] = st.cell.length[1];
  lay.text_px = std::max(12.0, style.width_px / 90.0);
  lay.margin = std::round(lay.text_px);
  lay.band = std::round(3.2 * lay.text_px);
  const double cell_w = style.width_px - 2 * lay.margin;
  if (cell_w < 1)
    throw std::invalid_argument("render: image width " + std::to_string(style.width_px) +
                                " leaves no room for the cell between its margins of " +
                                std::to_string(int(lay.margin)) + " pixels: give at least " +
                                std::to_string(int(2 * lay.margin) + 1));
  const double cell_h = std::round(cell_w * lay.l[1] / lay.l[0]);
  p.width = style.width_px;
  p.height = int(cell_h + 2 * lay.margin + lay.band);
  p.world[0] = p.world[1] = 0;
  p.world[2] = lay.l[0];
  p.world[3] = lay.l[1];
  p.viewport[0] = int(lay.margin);
  p.viewport[1] = int(lay.margin);
  p.viewport[2] = int(cell_w);
  p.viewport[3] = int(cell_h);
  const auto& d = st.particles.diameter;
  const double mean = d.empty() ? 1.0 : std::accumulate(d.begin(), d.end(), 0.0) / d.size();
  lay.mean_diameter_px = mean * cell_w / lay.l[0];
  return lay;
}

// Each disk, and its periodic images where it crosses the cell boundary.
void add_disks(const SystemState& st, const NetworkStyle& style, const Layout& lay, Picture& p) {
  const auto& ps = st.particles;
  for (int k = 0; k < ps.size(); ++k) {
    const double x = ps.sx[k] * lay.l[0], y = ps.sy[k] * lay.l[1], r = 0.5 * ps.diameter[k];
    for (int ix = -1; ix <= 1; ++ix) {
      for (int iy = -1; iy <= 1; ++iy) {
        const double cx = x + ix * lay.l[0], cy = y + iy * lay.l[1];
        if (cx + r < 0 || cx - r > lay.l[0] || cy + r < 0 || cy - r > lay.l[1]) continue;
        Disk disk;
        disk.x = cx;
        disk.y = cy;
        disk.radius = r;
        if (style.fill_disks) {
          disk.fill = kFill;
          disk.outline_px = 0;
        } else {
          disk.outline = kOutline;
          disk.outline_px = std::clamp(lay.mean_diameter_px / 25, 0.6, 2.0);
        }
        p.disks.push_back(disk);
      }
    }
  }
}

// A segment between the centers of i and j; across the boundary, one copy from each side.
void add_bond(const SystemState& st, int i, int j, double width_px, const Color& color, Picture& p) {
  const auto& ps = st.particles;
  PeriodicCell cell;
  cell.length[0] = st.cell.length[0];
  cell.length[1] = st.cell.length[1];
  double rx, ry;
  cell.separation(ps.sx[i], ps.sy[i], ps.sx[j], ps.sy[j], rx, ry);
  const double xi = ps.sx[i] * cell.length[0], yi = ps.sy[i] * cell.length[1];
  const double xj = ps.sx[j] * cell.length[0], yj = ps.sy[j] * cell.length[1];
  Segment s;
  s.width_px = width_px;
  s.color = color;
  s.x0 = xi;
  s.y0 = yi;
  s.x1 = xi + rx;
  s.y1 = yi + ry;
  p.segments.push_back(s);
  const bool crosses = std::abs(xi + rx - xj) > 1e-9 * cell.length[0] || std::abs(yi + ry - yj) > 1e-9 * cell.length[1];
  if (crosses) {
    s.x0 = xj - rx;
    s.y0 = yj - ry;
    s.x1 = xj;
    s.y1 = yj;
    p.segments.push_back(s);
  }
}

void add_cell_outline(const Layout& lay, Picture& p) {
  const double x0 = p.viewport[0], y0 = p.viewport[1], x1 = x0 + p.viewport[2], y1 = y0 + p.viewport[3];
  const double w = std::max(1.0, lay.text_px / 10);
  const Color black{0, 0, 0, 1};
  p.overlay.push_back({x0, y0, x1, y0, w, black, false});
  p.overlay.push_back({x1, y0, x1, y1, w, black, false});
  p.overlay.push_back({x1, y1, x0, y1, w, black, false});
  p.overlay.push_back({x0, y1, x0, y0, w, black, false});
}

// Legend: the title, then sample bands with their meaning, left to right.
void add_legend(const std::string& title, const std::vector<std::pair<Segment, std::string>>& keys, const Layout& lay,
                Picture& p) {
  const double top = p.viewport[1] + p.viewport[3];
  const Color ink{0.1f, 0.1f, 0.1f, 1};
  p.labels.push_back({lay.margin, top + 1.4 * lay.text_px, lay.text_px, title, ink});
  double x = lay.margin;
  const double y = top + 2.7 * lay.text_px;
  for (const auto& [sample, text] : keys) {
    Segment s = sample;
    s.x0 = x;
    s.x1 = x + 3 * lay.text_px;
    s.y0 = s.y1 = y - 0.35 * lay.text_px;
    p.overlay.push_back(s);
    x = s.x1 + 0.5 * lay.text_px;
    p.labels.push_back({x, y, lay.text_px, text, ink});
    x += text_width(text, lay.text_px) + 1.5 * lay.text_px;
  }
}

double max_width(const NetworkStyle& style, const Layout& lay) {
  return style.max_width_px > 0 ? style.max_width_px : std::max(2.0, 0.4 * lay.mean_diameter_px);
}

}  // namespace

Picture force_network(const SystemState& st, const NetworkStyle& style) {
  Picture p;
  const Layout lay = layout_of(st, style, p);
  add_disks(st, style, lay, p);
  const auto& c = st.contacts;
  double largest = 0;
  for (double f : c.normal_force) largest = std::max(largest, std::abs(f));
  const double scale = style.force_scale > 0 ? style.force_scale : largest;
  const double widest = max_width(style, lay);
  // Zero forces first, then by increasing |F_N|: the strong chains on top.
  std::vector<int> order(c.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::abs(c.normal_force[a]) < std::abs(c.normal_force[b]); });
  for (int q : order) {
    const double f = c.normal_force[q];
    const bool distant = (c.state[q] & kContact) == 0;
    const bool zero = std::abs(f) <= style.zero_force;
    const Color color = (zero || (distant && style.distant_blue)) ? kZero : (f > 0 ? kCompressive : kTensile);
    const double width = zero ? 1.0 : std::max(1.0, widest * std::min(1.0, std::abs(f) / scale));
    add_bond(st, c.i[q], c.j[q], width, color, p);
  }
  add_cell_outline(lay, p);
  std::vector<std::pair<Segment, std::string>> keys;
  keys.push_back({{0, 0, 0, 0, widest, kCompressive, false}, "compressive |F_N| = " + number(scale)});
  keys.push_back({{0, 0, 0, 0, widest / 2, kTensile, false}, "tensile " + number(scale / 2)});
  keys.push_back({{0, 0, 0, 0, 1.0, kZero, false}, style.distant_blue ? "zero or distant" : "zero"});
  add_legend(style.title, keys, lay, p);
  return p;
}

Picture displacement_field(const SystemState& from, const SystemState& to, const NetworkStyle& style) {
  if (from.particles.size() != to.particles.size())
    throw std::invalid_argument("render: the two states have different numbers of disks (" +
                                std::to_string(from.particles.size()) + " and " + std::to_string(to.particles.size()) +
                                ")");
  Picture p;
  const Layout lay = layout_of(from, style, p);
  add_disks(from, style, lay, p);
  // Contacts of `from` that are no longer contacts in `to` (both lists sorted by (i, j)).
  const auto& a = from.contacts;
  const auto& b = to.contacts;
  std::size_t q = 0;
  for (int k = 0; k < a.size(); ++k) {
    if (!(a.state[k] & kContact)) continue;
    while (q < b.i.size() && std::pair(b.i[q], b.j[q]) < std::pair(a.i[k], a.j[k])) ++q;
    const bool kept = q < b.i.size() && b.i[q] == a.i[k] && b.j[q] == a.j[k] && (b.state[q] & kContact);
    if (!kept) add_bond(from, a.i[k], a.j[k], std::max(2.0, 0.3 * lay.mean_diameter_px), kOpened, p);
  }
  // Displacements in real space (the cell changes too), periodic wrap on the reduced ones.
  const auto& s0 = from.particles;
  const auto& s1 = to.particles;
  std::vector<double> dx(s0.size()), dy(s0.size());
  double longest = 0;
  for (int k = 0; k < s0.size(); ++k) {
    const double wx = PeriodicCell::wrap_reduced(s1.sx[k] - s0.sx[k]),
                 wy = PeriodicCell::wrap_reduced(s1.sy[k] - s0.sy[k]);
    dx[k] = (s0.sx[k] + wx) * to.cell.length[0] - s0.sx[k] * from.cell.length[0];
    dy[k] = (s0.sy[k] + wy) * to.cell.length[1] - s0.sy[k] * from.cell.length[1];
    longest = std::max(longest, std::hypot(dx[k], dy[k]));
  }
  const double mean_d = lay.mean_diameter_px * lay.l[0] / p.viewport[2];
  const double magnification = style.magnification > 0 ? style.magnification : (longest > 0 ? 2 * mean_d / longest : 1);
  const double width = std::clamp(lay.mean_diameter_px / 12, 1.0, 3.0);
  for (int k = 0; k < s0.size(); ++k) {
    const double x = s0.sx[k] * lay.l[0], y = s0.sy[k] * lay.l[1];
    p.segments.push_back({x, y, x + magnification * dx[k], y + magnification * dy[k], width, kArrow, true});
  }
  add_cell_outline(lay, p);
  std::vector<std::pair<Segment, std::string>> keys;
  keys.push_back({{0, 0, 0, 0, width, kArrow, true},
                  "displacement x " + number(magnification) + " (largest " + number(longest) + ")"});
  keys.push_back({{0, 0, 0, 0, std::max(2.0, 0.3 * lay.mean_diameter_px), kOpened, false}, "contact opened"});
  add_legend(style.title, keys, lay, p);
  return p;
}

Picture force_increments(const SystemState& st, const ModuliResult& m, const NetworkStyle& style) {
  if (!m.stable)
    throw std::invalid_argument("render: the state is unstable (" + m.failed_dof + "): no elastic response to draw");
  Picture p;
  const Layout lay = layout_of(st, style, p);
  add_disks(st, style, lay, p);
  std::vector<int> shown = most_loaded_bonds(m.energy, 0.95);
  double largest = 0;
  for (int b : shown) largest = std::max(largest, std::abs(m.dfn[b]));
  const double scale = style.force_scale > 0 ? style.force_scale : largest;
  const double widest = max_width(style, lay);
  std::reverse(shown.begin(), shown.end());  // the most loaded on top
  for (int b : shown) {
    const int q = m.pairs[b];
    const double width = std::max(1.0, widest * std::min(1.0, std::abs(m.dfn[b]) / scale));
    add_bond(st, st.contacts.i[q], st.contacts.j[q], width, m.dfn[b] > 0 ? kCompressive : kTensile, p);
  }
  add_cell_outline(lay, p);
  std::vector<std::pair<Segment, std::string>> keys;
  keys.push_back({{0, 0, 0, 0, widest, kCompressive, false}, "dF_N / dP = " + number(scale) + " (more compression)"});
  keys.push_back({{0, 0, 0, 0, widest / 2, kTensile, false}, "less compression"});
  keys.push_back(
      {{0, 0, 0, 0, 0, kTensile, false},
       std::to_string(shown.size()) + " of " + std::to_string(m.energy.size()) + " contacts carry 95% of the energy"});
  add_legend(style.title, keys, lay, p);
  return p;
}

}  // namespace cohdem::pictures
