#include "host/io/lammps_data_file.hpp"

#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "host/io/file_errors.hpp"
#include "host/io/text_output.hpp"

namespace cohdem {
namespace {

constexpr double kPi = 3.14159265358979323846;

// One line of the file being read, split into whitespace-separated words (a `#` starts a comment).
struct Line {
  const std::string& path;
  int number = 0;
  std::vector<std::string> words;
  std::string comment;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputFileError(fmt::format("{}:{}: {}", path, number, what));
  }
  // Field k (0-based) named `name`, as a finite number.
  double number_at(std::size_t k, const char* name) const {
    if (k >= words.size()) fail(fmt::format("missing field {} ({})", k + 1, name));
    const std::string& w = words[k];
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(w, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != w.size()) fail(fmt::format("field {} ({}) = '{}' is not a number", k + 1, name, w));
    if (!std::isfinite(v)) fail(fmt::format("field {} ({}) = '{}' is not finite", k + 1, name, w));
    return v;
  }
  long long integer_at(std::size_t k, const char* name) const {
    const double v = number_at(k, name);
    if (v != std::floor(v) || std::fabs(v) > 9.0e15)
      fail(fmt::format("field {} ({}) = '{}' is not an integer", k + 1, name, words[k]));
    return static_cast<long long>(v);
  }
};

Line split(const std::string& path, int number, const std::string& text) {
  Line line{path, number, {}, {}};
  const std::size_t hash = text.find('#');
  if (hash != std::string::npos) line.comment = text.substr(hash + 1);
  std::istringstream words(text.substr(0, hash));
  for (std::string w; words >> w;) line.words.push_back(w);
  return line;
}

bool ends_with(const Line& l, std::initializer_list<const char*> tail) {
  if (l.words.size() < tail.size()) return false;
  std::size_t k = l.words.size() - tail.size();
  for (const char* t : tail)
    if (l.words[k++] != t) return false;
  return true;
}

// A header line: the atom count, the box, or a count of something else (ignored when it is
// zero: disks have no bonds).
void read_header(const Line& l, long long& atoms, bool box[2], LammpsData& d) {
  if (ends_with(l, {"atoms"}) && l.words.size() == 2) {
    atoms = l.integer_at(0, "atom count");
    if (atoms < 1) l.fail(fmt::format("atom count {} is not positive", atoms));
    return;
  }
  for (int a = 0; a < 2; ++a) {
    const bool x = a == 0;
    if (ends_with(l, {x ? "xlo" : "ylo", x ? "xhi" : "yhi"}) && l.words.size() == 4) {
      const double lo = l.number_at(0, x ? "xlo" : "ylo"), hi = l.number_at(1, x ? "xhi" : "yhi");
      if (!(hi > lo)) l.fail(fmt::format("empty box: {} {} {}", x ? "xlo xhi =" : "ylo yhi =", lo, hi));
      d.lo[a] = lo;
      d.length[a] = hi - lo;
      box[a] = true;
      return;
    }
  }
  if (ends_with(l, {"zlo", "zhi"})) return;
  if (ends_with(l, {"xy", "xz", "yz"})) l.fail("a tilted (triclinic) box is not supported: the cell is orthogonal");
  if (l.words.size() >= 2) {
    const bool count = l.words[0].size() < 18 && l.words[0].find_first_not_of("0123456789") == std::string::npos;
    if (count && (ends_with(l, {"atom", "types"}) || std::stoll(l.words[0]) == 0)) return;
  }
  std::string words;
  for (const std::string& w : l.words) words += (words.empty() ? "" : " ") + w;
  l.fail(fmt::format("unsupported header line '{}' (disks have atoms, atom types and a box only)", words));
}

}  // namespace

LammpsData read_lammps_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputFileError(fmt::format("cannot read LAMMPS data file '{}'", path));
  LammpsData d;
  long long atoms = -1;
  bool box[2] = {false, false};
  std::string section, text;
  int number = 0;
  std::unordered_map<long long, int> index;  // atom id -> row
  std::vector<char> has_velocity;
  std::getline(in, text);  // the title line
  ++number;
  std::vector<double> x, y;
  ParticleSnapshot& p = d.particles;
  while (std::getline(in, text)) {
    ++number;
    const Line l = split(path, number, text);
    if (l.words.empty()) continue;
    const std::string& first = l.words[0];
    if (first == "Atoms" || first == "Velocities" || first == "Masses") {
      if (l.words.size() > 1) l.fail(fmt::format("unexpected text after the section name {}", first));
      if (first == "Atoms") {
        std::istringstream style(l.comment);
        std::string name;
        if (style >> name && name != "sphere")
          l.fail(fmt::format("atom style '{}': only atom_style sphere (id type diameter density x y z) is read", name));
        if (atoms < 0) l.fail("the Atoms section comes before the atom count ('N atoms')");
        if (!box[0] || !box[1]) l.fail("the Atoms section comes before the box ('xlo xhi', 'ylo yhi')");
      }
      if (first == "Velocities" && section != "Atoms" && section != "Masses")
        l.fail("the Velocities section must follow the Atoms section");
      section = first;
      continue;
    }
    if (section.empty()) {
      read_header(l, atoms, box, d);
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(first[0])))
      l.fail(fmt::format("unsupported section '{}' (read: Atoms, Velocities, Masses)", first));
    if (section == "Masses") continue;  // per-type masses: atom_style sphere takes them from the density
    const long long id = l.integer_at(0, "atom-ID");
    if (section == "Atoms") {
      if (l.words.size() != 7 && l.words.size() != 10)
        l.fail(
            fmt::format("{} fields; an Atoms row of atom_style sphere has 7 or 10: id type diameter density x y z "
                        "[ix iy iz]",
                        l.words.size()));
      if (!index.emplace(id, int(d.id.size())).second) l.fail(fmt::format("atom-ID {} is repeated", id));
      if (static_cast<long long>(d.id.size()) >= atoms)
        l.fail(fmt::format("more rows in the Atoms section than the {} atoms of the header", atoms));
      const long long type = l.integer_at(1, "atom-type");
      if (type < 1) l.fail(fmt::format("field 2 (atom-type) = {} is not positive", type));
      const double diameter = l.number_at(2, "diameter"), density = l.number_at(3, "density");
      if (!(diameter > 0)) l.fail(fmt::format("field 3 (diameter) = {} is not positive", diameter));
      if (!(density > 0)) l.fail(fmt::format("field 4 (density) = {} is not positive", density));
      const double px = l.number_at(4, "x"), py = l.number_at(5, "y");
      l.number_at(6, "z");
      for (int a = 0; a < 2; ++a) {
        const double v = a == 0 ? px : py;
        if (v < d.lo[a] || v > d.lo[a] + d.length[a])
          l.fail(fmt::format("field {} ({}) = {} is outside the box [{}, {}]", 5 + a, a == 0 ? "x" : "y", v, d.lo[a],
                             d.lo[a] + d.length[a]));
      }
      d.id.push_back(id);
      d.line.push_back(l.number);
      d.type.push_back(int(type));
      d.density.push_back(density);
      p.diameter.push_back(diameter);
      x.push_back(px);
      y.push_back(py);
    } else {  // Velocities: id vx vy vz wx wy wz
      if (l.words.size() != 7)
        l.fail(fmt::format("{} fields; a Velocities row of atom_style sphere has 7: id vx vy vz wx wy wz",
                           l.words.size()));
      const auto row = index.find(id);
      if (row == index.end()) l.fail(fmt::format("atom-ID {} is not in the Atoms section", id));
      has_velocity.resize(d.id.size(), 0);
      if (has_velocity[row->second]) l.fail(fmt::format("atom-ID {} is repeated", id));
      has_velocity[row->second] = 1;
      for (std::size_t k = 1; k < 7; ++k) l.number_at(k, "velocity");
      p.vx.resize(d.id.size(), 0.0);
      p.vy.resize(d.id.size(), 0.0);
      p.omega.resize(d.id.size(), 0.0);
      p.vx[row->second] = l.number_at(1, "vx");
      p.vy[row->second] = l.number_at(2, "vy");
      p.omega[row->second] = l.number_at(6, "wz");
      d.has_velocities = true;
    }
  }
  if (in.bad()) throw InputFileError(fmt::format("cannot read LAMMPS data file '{}'", path));
  if (section.empty()) throw InputFileError(fmt::format("{}:{}: no Atoms section", path, number));
  if (static_cast<long long>(d.id.size()) != atoms)
    throw InputFileError(
        fmt::format("{}:{}: the header gives {} atoms, the Atoms section holds {}", path, number, atoms, d.id.size()));
  const int n = int(d.id.size());
  std::vector<double> diameter = std::move(p.diameter), vx = std::move(p.vx), vy = std::move(p.vy),
                      omega = std::move(p.omega);
  p.resize(n);
  for (int k = 0; k < n; ++k) {
    // x = xhi lies on the boundary, the same point as xlo.
    const double sx = (x[k] - d.lo[0]) / d.length[0], sy = (y[k] - d.lo[1]) / d.length[1];
    p.sx[k] = sx < 1.0 ? sx : 0.0;
    p.sy[k] = sy < 1.0 ? sy : 0.0;
    p.diameter[k] = diameter[k];
    if (d.has_velocities) {
      p.vx[k] = vx[k];
      p.vy[k] = vy[k];
      p.omega[k] = omega[k];
    }
  }
  return d;
}

double lammps_sphere_density(double mass, double diameter) {
  const double r = 0.5 * diameter;
  return mass / (4.0 / 3.0 * kPi * r * r * r);
}

void write_lammps_data(const std::string& path, const SystemState& state, const std::string& title) {
  if (is_sheared(state.cell))
    throw InputFileError(path + ": the state has a sheared cell (tilt " + std::to_string(state.cell.tilt) +
                         "): a LAMMPS data file of a sheared (triclinic) cell is not written yet");
  const ParticleSnapshot& p = state.particles;
  const double l1 = state.cell.length[0], l2 = state.cell.length[1];
  TextOutput(path).write([&](std::FILE* f) {
    fmt::print(f, "{}\n\n{} atoms\n1 atom types\n\n", title, p.size());
    fmt::print(f, "0 {:.17g} xlo xhi\n0 {:.17g} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n", l1, l2);
    for (int k = 0; k < p.size(); ++k)
      fmt::print(f, "{} 1 {:.17g} {:.17g} {:.17g} {:.17g} 0\n", k + 1, p.diameter[k],
                 lammps_sphere_density(p.mass[k], p.diameter[k]), l1 * p.sx[k], l2 * p.sy[k]);
    fmt::print(f, "\nVelocities\n\n");
    for (int k = 0; k < p.size(); ++k)
      fmt::print(f, "{} {:.17g} {:.17g} 0 0 0 {:.17g}\n", k + 1, p.vx[k], p.vy[k], p.omega[k]);
  });
}

}  // namespace cohdem
