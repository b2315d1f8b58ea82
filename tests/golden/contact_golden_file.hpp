#pragma once
// Reader of the contact-law golden data (tests/golden/contact_law.txt, format in its header,
// written by make_contact_golden.py): per case, the parameters, the disks and pairs fed to the
// pair kernel and the outputs the model's law gives for them.
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernels/contact_params.hpp"

namespace cohdem::test {

struct GoldenDisk {
  double sx, sy, vx, vy, pvx, pvy, omega, diameter, mass, inertia;
};

struct GoldenPair {
  int i, j;
  double f_t, gamma;  // history before the step
};

struct GoldenPairOutput {
  int state;
  std::vector<std::string> tags;
  double f_n, f_t, gamma, fx, fy, torque_i, torque_j, rx, ry;
};

struct GoldenDiskOutput {
  double fx, fy, torque, static_fx, static_fy, static_torque;
};

struct GoldenTolerance {
  double rel = 0.0, scale = 0.0;
  double absolute() const { return rel * scale; }
};

struct GoldenCase {
  std::string name;
  std::map<std::string, double> params;
  double dt = 0.0;
  double length[2] = {0.0, 0.0}, rate[2] = {0.0, 0.0};
  std::map<std::string, GoldenTolerance> tolerances;
  std::vector<GoldenDisk> disks;
  std::vector<GoldenPair> pairs;
  std::vector<GoldenPairOutput> pair_outputs;
  std::vector<GoldenDiskOutput> disk_outputs;
  double stress[2][2] = {{0, 0}, {0, 0}}, static_stress[2][2] = {{0, 0}, {0, 0}};

  double param(const std::string& key) const {
    const auto it = params.find(key);
    if (it == params.end()) throw std::runtime_error("golden case " + name + " lacks param " + key);
    return it->second;
  }
  // Each parameter by its name in the table (kernels/contact_param_table.hpp): the file gives
  // every one, the optional dashpots as 0 (the model's law has none).
  ContactParams contact_params() const {
    ContactParams p;
    for_each_contact_param([&](const ContactParamRow& row) { p.*row.value = param(row.name); });
    return p;
  }
  double tolerance(const std::string& quantity) const {
    const auto it = tolerances.find(quantity);
    if (it == tolerances.end()) throw std::runtime_error("golden case " + name + " lacks tolerance " + quantity);
    return it->second.absolute();
  }
};

namespace golden_detail {

// One line's fields after its keyword, read strictly: a field that is missing, not a number or
// left over is an error naming the line.
class Fields {
 public:
  Fields(std::istringstream& in, int line) : in_(in), line_(line) {}

  std::string word() {
    std::string w;
    if (!(in_ >> w)) fail("missing field");
    return w;
  }
  double number() {
    const std::string w = word();
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);  // correctly rounded: the file's 17 digits give its doubles
    if (end != w.c_str() + w.size()) fail("not a number: " + w);
    return v;
  }
  int integer() {
    const std::string w = word();
    std::size_t used = 0;
    const int v = std::stoi(w, &used);
    if (used != w.size()) fail("not an integer: " + w);
    return v;
  }
  void index(int expected) {
    if (integer() != expected) fail("entries out of order");
  }
  void end() {
    std::string extra;
    if (in_ >> extra) fail("extra field: " + extra);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("contact golden file, line " + std::to_string(line_) + ": " + what);
  }

 private:
  std::istringstream& in_;
  int line_;
};

inline std::vector<std::string> split_tags(const std::string& joined) {
  std::vector<std::string> tags;
  std::string tag;
  std::istringstream in(joined);
  while (std::getline(in, tag, '+')) tags.push_back(tag);
  return tags;
}

}  // namespace golden_detail

inline std::vector<GoldenCase> read_contact_golden(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot open " + path);
  std::vector<GoldenCase> cases;
  GoldenCase* c = nullptr;
  bool format_seen = false;
  int declared_disks = -1, declared_pairs = -1;  // the counts a case announces
  std::string text;
  for (int line = 1; std::getline(file, text); ++line) {
    std::istringstream in(text);
    std::string key;
    if (!(in >> key) || key[0] == '#') continue;
    golden_detail::Fields f(in, line);
    if (key == "format") {
      if (f.word() != "cohdem_contact_golden" || f.integer() != 1) f.fail("unknown format");
      format_seen = true;
    } else if (key == "case") {
      if (c) f.fail("case inside a case");
      cases.emplace_back();
      c = &cases.back();
      c->name = f.word();
    } else if (!c) {
      f.fail("'" + key + "' outside a case");
    } else if (key == "param") {
      const std::string name = f.word();
      c->params[name] = f.number();
    } else if (key == "dt") {
      c->dt = f.number();
    } else if (key == "cell") {
      for (double* v : {&c->length[0], &c->length[1], &c->rate[0], &c->rate[1]}) *v = f.number();
    } else if (key == "tolerance") {
      const std::string quantity = f.word();
      GoldenTolerance& t = c->tolerances[quantity];
      t.rel = f.number();
      t.scale = f.number();
    } else if (key == "disks") {
      declared_disks = f.integer();
    } else if (key == "pairs") {
      declared_pairs = f.integer();
    } else if (key == "disk") {
      f.index(int(c->disks.size()));
      GoldenDisk d;
      for (double* v : {&d.sx, &d.sy, &d.vx, &d.vy, &d.pvx, &d.pvy, &d.omega, &d.diameter, &d.mass, &d.inertia}) {
        *v = f.number();
      }
      c->disks.push_back(d);
    } else if (key == "pair") {
      f.index(int(c->pairs.size()));
      GoldenPair p;
      p.i = f.integer();
      p.j = f.integer();
      p.f_t = f.number();
      p.gamma = f.number();
      c->pairs.push_back(p);
    } else if (key == "expect_pair") {
      f.index(int(c->pair_outputs.size()));
      GoldenPairOutput o;
      o.state = f.integer();
      o.tags = golden_detail::split_tags(f.word());
      for (double* v : {&o.f_n, &o.f_t, &o.gamma, &o.fx, &o.fy, &o.torque_i, &o.torque_j, &o.rx, &o.ry}) {
        *v = f.number();
      }
      c->pair_outputs.push_back(o);
    } else if (key == "expect_disk") {
      f.index(int(c->disk_outputs.size()));
      GoldenDiskOutput o;
      for (double* v : {&o.fx, &o.fy, &o.torque, &o.static_fx, &o.static_fy, &o.static_torque}) *v = f.number();
      c->disk_outputs.push_back(o);
    } else if (key == "expect_stress" || key == "expect_static_stress") {
      double(&s)[2][2] = key == "expect_stress" ? c->stress : c->static_stress;
      for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b) s[a][b] = f.number();
      }
    } else if (key == "end_case") {
      if (int(c->disks.size()) != declared_disks || int(c->pairs.size()) != declared_pairs ||
          c->pair_outputs.size() != c->pairs.size() || c->disk_outputs.size() != c->disks.size()) {
        f.fail("case " + c->name + " does not hold the disks, pairs and outputs it announces");
      }
      c = nullptr;
      declared_disks = declared_pairs = -1;
    } else {
      f.fail("unknown keyword " + key);
    }
    f.end();
  }
  if (!format_seen || c) throw std::runtime_error(path + ": no format line, or a case left open");
  return cases;
}

}  // namespace cohdem::test
