// Scene parsing and validation with toml++. Every rule of scene.hpp is checked here, once, so
// the rest of the engine can trust a Scene; see docs/SCENES.md for the keys and their ranges.
#include "host/scene/scene.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <climits>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <utility>

namespace cohdem {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHexagonalPacking = 0.9069;  // pi / (2 sqrt 3): no disk packing is denser

// Unset stiffnesses (negative) resolve to the model's defaults (docs/MODEL.md section 3); shared by parse and the
// derived quantities so a hand-built MaterialSpec behaves like a parsed one.
double tangential_stiffness(const MaterialSpec& m) { return m.k_t < 0 ? m.k_n : m.k_t; }
double rolling_stiffness(const MaterialSpec& m, const GrainsSpec& g) {
  return m.k_r < 0 ? 1e-4 * m.k_n * g.d_max * g.d_max : m.k_r;
}
double damping_ratio(double e_n) {
  if (e_n >= 1) return 0.0;  // elastic: no dashpot (and no -0.0)
  const double l = std::log(e_n);
  return -l / std::sqrt(kPi * kPi + l * l);
}

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date/time";
  }
}

// Reads the keys of one table: rejects unknown keys up front, then type-checks each read.
class TableReader {
 public:
  TableReader(const std::string& source, std::string name, const toml::table* table,
              std::initializer_list<const char*> allowed)
      : source_(source), name_(std::move(name)), table_(table) {
    if (!table_) return;
    std::string list;
    for (const char* k : allowed) list += (list.empty() ? "" : ", ") + std::string(k);
    for (auto&& [key, node] : *table_) {
      bool known = false;
      for (const char* k : allowed) known = known || key.str() == k;
      if (!known) fail(fmt::format("unknown key '{}.{}' (allowed in [{}]: {})", name_, key.str(), name_, list));
    }
  }

  bool has(const char* key) const { return table_ && table_->contains(key); }

  // Integers are accepted where floats are expected; non-finite values never are.
  bool number(const char* key, double& out) const {
    const toml::node* n = find(key);
    if (!n) return false;
    if (const auto* i = n->as_integer()) {
      out = static_cast<double>(i->get());
    } else if (const auto* f = n->as_floating_point()) {
      out = f->get();
      if (!std::isfinite(out)) fail(fmt::format("{} = {} must be a finite number", full(key), out));
    } else {
      fail(fmt::format("{} must be a number, got {}", full(key), type_name(*n)));
    }
    return true;
  }

  bool integer(const char* key, long long& out) const {
    const toml::node* n = find(key);
    if (!n) return false;
    const auto* i = n->as_integer();
    if (!i) fail(fmt::format("{} must be an integer, got {}", full(key), type_name(*n)));
    out = i->get();
    return true;
  }

  bool string(const char* key, std::string& out) const {
    const toml::node* n = find(key);
    if (!n) return false;
    const auto* s = n->as_string();
    if (!s) fail(fmt::format("{} must be a string, got {}", full(key), type_name(*n)));
    out = s->get();
    return true;
  }

  // A number or an array of numbers.
  bool numbers(const char* key, std::vector<double>& out) const {
    const toml::node* n = find(key);
    if (!n) return false;
    out.clear();
    const toml::array* a = n->as_array();
    if (!a) fail(fmt::format("{} must be an array of numbers, got {}", full(key), type_name(*n)));
    for (const toml::node& e : *a) {
      if (const auto* i = e.as_integer())
        out.push_back(double(i->get()));
      else if (const auto* f = e.as_floating_point(); f && std::isfinite(f->get()))
        out.push_back(f->get());
      else
        fail(fmt::format("{} must be an array of finite numbers, got an element that is {}", full(key), type_name(e)));
    }
    return true;
  }

  // A string or an array of strings.
  bool strings(const char* key, std::vector<std::string>& out) const {
    const toml::node* n = find(key);
    if (!n) return false;
    out.clear();
    if (const auto* s = n->as_string()) {
      out.push_back(s->get());
      return true;
    }
    const toml::array* a = n->as_array();
    if (!a) fail(fmt::format("{} must be a string or an array of strings, got {}", full(key), type_name(*n)));
    for (const toml::node& e : *a) {
      const auto* s = e.as_string();
      if (!s) fail(fmt::format("{} must be an array of strings, got an element that is {}", full(key), type_name(e)));
      out.push_back(s->get());
    }
    if (out.empty()) fail(fmt::format("{} = [] is out of range: allowed at least one sample type", full(key)));
    return true;
  }

  bool boolean(const char* key, bool& out) const {
    const toml::node* n = find(key);
    if (!n) return false;
    const auto* b = n->as_boolean();
    if (!b) fail(fmt::format("{} must be a boolean (true or false), got {}", full(key), type_name(*n)));
    out = b->get();
    return true;
  }

  std::string full(const char* key) const { return name_ + "." + key; }

  [[noreturn]] void fail(const std::string& what) const {
    throw SceneError(fmt::format("scene {}: {}", source_, what));
  }

  // "<key> = <value> is out of range: allowed <range>[: <why>]" unless ok.
  template <class T>
  void require(bool ok, const char* key, T value, const std::string& range, const std::string& why = "") const {
    if (ok) return;
    fail(fmt::format("{} = {} is out of range: allowed {}{}", full(key), value, range, why.empty() ? "" : ": " + why));
  }

  // Reads and range-checks an int-sized integer in [lo, hi].
  void count(const char* key, int& out, long long lo, long long hi = INT_MAX) const {
    long long v = out;
    if (!integer(key, v)) return;
    require(v >= lo && v <= hi, key, v, fmt::format("[{}, {}]", lo, hi));
    out = static_cast<int>(v);
  }

  void positive(const char* key, double& out) const {
    if (number(key, out)) require(out > 0, key, out, "(0, inf)");
  }
  void non_negative(const char* key, double& out) const {
    if (number(key, out)) require(out >= 0, key, out, "[0, inf)");
  }

 private:
  const toml::node* find(const char* key) const { return table_ ? table_->get(key) : nullptr; }

  const std::string& source_;
  std::string name_;
  const toml::table* table_;
};

// One choice among fixed words, e.g. on_failure = "stop" | "continue".
void choose(const TableReader& r, const char* key, std::string& out, std::initializer_list<const char*> words) {
  if (!r.string(key, out)) return;
  std::string list;
  for (const char* w : words) {
    if (out == w) return;
    list += (list.empty() ? "" : " | ") + fmt::format("\"{}\"", w);
  }
  r.fail(fmt::format("{} = \"{}\" is not allowed: allowed {}", r.full(key), out, list));
}

const toml::table* sub_table(const toml::table& root, const std::string& source, const char* name) {
  const toml::node* n = root.get(name);
  if (!n) return nullptr;
  if (!n->is_table())
    throw SceneError(fmt::format("scene {}: '{}' must be a table [{}], got {}", source, name, name, type_name(*n)));
  return n->as_table();
}

void read_material(const TableReader& r, MaterialSpec& m) {
  r.positive("K_N", m.k_n);
  r.positive("K_T", m.k_t);
  r.non_negative("K_R", m.k_r);
  r.non_negative("mu", m.mu);
  r.non_negative("mu_R", m.mu_r);
  if (r.number("e_N", m.e_n)) r.require(m.e_n > 0 && m.e_n <= 1, "e_N", m.e_n, "(0, 1]");
  if (r.number("tangential_damping", m.tangential_damping)) {
    r.require(m.tangential_damping >= 0 && m.tangential_damping <= 1, "tangential_damping", m.tangential_damping,
              "[0, 1]");
  }
  if (r.number("rolling_damping", m.rolling_damping)) {
    r.require(m.rolling_damping >= 0 && m.rolling_damping <= 1, "rolling_damping", m.rolling_damping, "[0, 1]");
  }
  r.non_negative("F0", m.f0);
  if (r.number("D0", m.d0)) r.require(m.d0 >= 0, "D0", m.d0, "[0, inf)");
  r.require(m.f0 == 0 || m.d0 > 0, "D0", m.d0, "(0, inf) when F0 > 0");
}

void read_grains(const TableReader& r, GrainsSpec& g) {
  r.positive("d_max", g.d_max);
  r.positive("mass_max", g.mass_max);
  r.number("d_min", g.d_min);
  r.require(g.d_min > 0 && g.d_min <= g.d_max, "d_min", g.d_min, fmt::format("(0, d_max = {}]", g.d_max));
}

void read_sample(const TableReader& r, const MaterialSpec& m, SampleSpec& s) {
  std::vector<std::string> types;
  if (r.strings("type", types)) {
    s.types.clear();
    for (const std::string& t : types) {
      if (t == "type1")
        s.types.push_back(SampleType::type1);
      else if (t == "type2")
        s.types.push_back(SampleType::type2);
      else if (t == "cohesionless")
        s.types.push_back(SampleType::cohesionless);
      else
        r.fail(fmt::format("sample.type = \"{}\" is not allowed: allowed \"type1\" | \"type2\" | \"cohesionless\"", t));
    }
  } else if (m.f0 == 0) {
    s.types = {SampleType::cohesionless};
  }
  for (SampleType t : s.types) {
    if (t == SampleType::cohesionless && m.f0 > 0)
      r.fail("sample.type = \"cohesionless\" needs material.F0 = 0 (it is a cohesionless preparation)");
    if (t != SampleType::cohesionless && m.f0 == 0)
      r.fail(
          fmt::format("sample.type = \"{}\" needs adhesion, material.F0 > 0; a cohesionless scene uses "
                      "sample.type = \"cohesionless\"",
                      sample_type_name(t)));
  }
  long long n = s.n;
  if (r.integer("N", n)) r.require(n >= 2 && n <= 100000000, "N", n, "[2, 100000000]");
  s.n = static_cast<int>(n);
  if (r.number("phi", s.phi)) {
    std::string why = "random sequential insertion, which starts the hard-disk fluid, cannot reach more than 0.5";
    if (s.phi > kHexagonalPacking) why += "; above 0.9069 no cell can hold the disks at all";
    r.require(s.phi > 0 && s.phi <= 0.5, "phi", s.phi, "(0, 0.5]", why);
  }
  long long seed = 0;
  if (r.integer("seed", seed)) {
    r.require(seed >= 0, "seed", seed, fmt::format("[0, {}]", LLONG_MAX));
    s.seed = static_cast<std::uint64_t>(seed);
  }
  r.count("samples", s.samples, 1);
  r.count("mc_sweeps", s.mc_sweeps, 0);
  r.positive("V0_over_Vstar", s.v0);
  r.positive("aggregation_time", s.aggregation_time);
}

// Bounds that keep a program's plan and scales finite: absolute pressures, the steps of a decade,
// and the states of one branch of the program.
constexpr double kMaxPressure = 1e300;
constexpr long long kMaxStepsPerDecade = 10000;
constexpr int kMaxProgramStates = 100000;

// Exactly one pressure unit: P_star, P_over_KN or P; every pressure of the program is converted
// to the absolute P here.
void read_program(const TableReader& r, const MaterialSpec& m, const GrainsSpec& g, ProgramSpec& p) {
  choose(r, "type", p.type, {"compress"});
  std::string given;
  for (const char* k : {"P_star", "P_over_KN", "P"})
    if (r.has(k)) given += (given.empty() ? "" : " and ") + r.full(k);
  const char* choice =
      "exactly one of program.P_star (= a P / F0), program.P_over_KN (= P / K_N)"
      " or program.P (absolute), each in [0, inf)";
  if (given.empty()) r.fail(fmt::format("no pressure given: give {}", choice));
  if (given.find(" and ") != std::string::npos) r.fail(fmt::format("{} are given: give {}", given, choice));
  const char* unit = r.has("P_star") ? "P_star" : r.has("P_over_KN") ? "P_over_KN" : "P";
  const std::string unit_s = unit;
  if (unit_s == "P_star" && m.f0 == 0)
    r.fail(
        "program.P_star needs adhesion, allowed only when material.F0 > 0 (P* = a P / F0);"
        " a cohesionless scene gives program.P_over_KN or program.P");
  const double scale = unit_s == "P_star" ? m.f0 / g.d_max : unit_s == "P_over_KN" ? m.k_n : 1.0;
  for (const char* other : {"P_star_max", "P_over_KN_max", "P_max"}) {
    if (r.has(other) && std::string(other) != unit_s + "_max")
      r.fail(fmt::format("program.{} does not match the unit of program.{}: give program.{}_max", other, unit, unit));
  }
  // Pressures whose steps (a tenth of a decade and more above them) and derived scales stay finite.
  const double highest = kMaxPressure / scale;
  double v = 0;
  r.number(unit, v);
  r.require(v >= 0 && v <= highest, unit, v, fmt::format("[0, {:g}]", highest));
  p.pressure = v * scale;
  const std::string max_key = unit_s + "_max";
  double top = v;
  if (r.number(max_key.c_str(), top))
    r.require(top >= v && top <= highest, max_key.c_str(), top,
              fmt::format("[{} = {}, {:g}]", r.full(unit), v, highest));
  p.max_pressure = top * scale;
  r.count("steps_per_decade", p.steps_per_decade, 1, kMaxStepsPerDecade);
  r.boolean("decompress", p.decompress);
  p.decompression_steps_per_decade = p.steps_per_decade;
  r.count("decompression_steps_per_decade", p.decompression_steps_per_decade, 1, kMaxStepsPerDecade);
  if (v > 0 && top > v) {
    const double states = std::log10(top / v) * std::max(p.steps_per_decade, p.decompression_steps_per_decade);
    if (states > kMaxProgramStates)
      r.fail(
          fmt::format("program.steps_per_decade = {} over the {:.3g} decades from {} = {} to {} = {} makes {:.3g} "
                      "states per branch: allowed at most {}",
                      std::max(p.steps_per_decade, p.decompression_steps_per_decade), std::log10(top / v), r.full(unit),
                      v, r.full(max_key.c_str()), top, states, kMaxProgramStates));
  }
  std::vector<double> cycles;
  if (r.numbers("cycles", cycles)) {
    double previous = v;
    for (double c : cycles) {
      r.require(c > previous && c < top, "cycles", c,
                fmt::format("increasing values in ({}, {}) (above the start, below {})", v, top, max_key),
                "each cycle unloads from that pressure to the start and reloads past it");
      previous = c;
      p.cycles.push_back(c * scale);
    }
  }
  if (v == 0 && top > 0)
    r.fail(fmt::format("program.{} = 0 cannot start a stepwise compression: give a start > 0", unit));
  r.positive("max_time", p.max_time);
  std::string on_failure = p.stop_on_failure ? "stop" : "continue";
  choose(r, "on_failure", on_failure, {"stop", "continue"});
  p.stop_on_failure = on_failure == "stop";
  r.boolean("moduli", p.moduli);
  r.boolean("moduli_geometric", p.moduli_geometric);
}

void read_numerics(const TableReader& r, const MaterialSpec& m, const GrainsSpec& g, NumericsSpec& n) {
  // Checked even when not given: the default 0.05 is unstable for a very stiff K_T or K_R.
  const bool given = r.number("dt_fraction", n.dt_fraction);
  const double limit = stable_dt_fraction(m, g);
  // Shown rounded down to 4 digits, so that the printed bound itself is accepted.
  const double digit = std::pow(10.0, std::floor(std::log10(limit)) - 3);
  r.require(n.dt_fraction > 0 && n.dt_fraction <= limit, "dt_fraction", n.dt_fraction,
            fmt::format("(0, {:.4g}]", std::floor(limit / digit) * digit),
            fmt::format("{}the stability estimate of the explicit scheme for this material and "
                        "these grains (docs/SCENES.md)",
                        given ? "" : "default value; "));
  r.positive("skin", n.skin);
  r.positive("inertia_number", n.inertia_number);
  r.positive("cell_mass", n.cell_mass);
  r.non_negative("cell_damping", n.cell_damping);
  r.count("check_every", n.check_every, 1);
  if (r.number("local_damping", n.local_damping))
    r.require(n.local_damping >= 0 && n.local_damping < 1, "local_damping", n.local_damping, "[0, 1)");
  r.non_negative("local_damping_settle_time", n.local_damping_settle_time);
}

// The neighbor list's nearest-image convention needs a cell at least twice the neighbor cutoff
// (d_max + D0 + skin) wide. The cell shrinks under compression, so N disks of the mean area must
// give that width even at the densest packing: too few disks are refused here, not mid-run.
void check_cell_holds_cutoff(const TableReader& r, const Scene& s) {
  const double a = s.grains.d_max, b = s.grains.d_min;
  const double mean_area = kPi / 4.0 * (a * a + a * b + b * b) / 3.0;  // diameters uniform in [b, a]
  const double cutoff = a + (s.material.f0 > 0 ? s.material.d0 : 0.0) + s.numerics.skin * a;
  const double fewest = std::ceil(kHexagonalPacking * 4.0 * cutoff * cutoff / mean_area);
  r.require(s.sample.n >= fewest, "N", s.sample.n, fmt::format("[{}, 100000000] for these grains, D0 and skin", fewest),
            fmt::format("the periodic cell must stay at least twice the neighbor cutoff d_max + D0 + skin = {:.4g} "
                        "wide even at the densest packing (Phi = {})",
                        cutoff, kHexagonalPacking));
}

void read_equilibrium(const TableReader& r, EquilibriumSpec& e) {
  r.positive("force", e.force);
  r.positive("moment", e.moment);
  r.positive("stress", e.stress);
  r.positive("kinetic", e.kinetic);
}

void read_output(const TableReader& r, OutputSpec& o) {
  if (r.string("directory", o.directory) && o.directory.empty())
    r.fail("output.directory = \"\" is out of range: allowed a non-empty folder name");
  r.count("timeseries_every", o.timeseries_every, 1);
  r.non_negative("progress_seconds", o.progress_seconds);
  r.boolean("render", o.render);
  r.count("render_width", o.render_width, 16);
  r.require(o.render_width <= 16384, "render_width", o.render_width, "[16, 16384]");
}

void read_analysis(const TableReader& r, AnalysisSpec& a) {
  r.boolean("at_end", a.at_end);
  r.positive("mesh_per_a", a.mesh_per_a);
  r.count("supersampling", a.supersampling, 1);
  r.count("histogram_bins", a.histogram_bins, 1);
}

}  // namespace

Scene parse_scene(const std::string& toml_text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    throw SceneError(fmt::format("scene {}: TOML syntax error at line {}, column {}: {}", source_name, at.line,
                                 at.column, e.description()));
  }
  static constexpr const char* kTables[] = {"material", "grains",      "sample", "program",
                                            "numerics", "equilibrium", "output", "analysis"};
  for (auto&& [key, node] : root) {
    bool known = false;
    for (const char* t : kTables) known = known || key.str() == t;
    if (!known)
      throw SceneError(
          fmt::format("scene {}: unknown {} '{}' (allowed tables: [material] [grains] [sample] [program] "
                      "[numerics] [equilibrium] [output] [analysis])",
                      source_name, node.is_table() ? "table" : "key", key.str()));
  }

  Scene s;
  s.text = toml_text;
  s.source = source_name;
  const std::string& src = s.source;
  auto reader = [&](const char* name, std::initializer_list<const char*> keys) {
    return TableReader(src, name, sub_table(root, src, name), keys);
  };
  // Fixed order whatever the file's: later tables depend on the material and grains.
  read_material(reader("material",
                       {"K_N", "K_T", "K_R", "mu", "mu_R", "e_N", "tangential_damping", "rolling_damping", "F0", "D0"}),
                s.material);
  read_grains(reader("grains", {"d_max", "d_min", "mass_max"}), s.grains);
  s.material.k_t = tangential_stiffness(s.material);
  s.material.k_r = rolling_stiffness(s.material, s.grains);
  const TableReader sample =
      reader("sample", {"type", "N", "phi", "seed", "samples", "mc_sweeps", "V0_over_Vstar", "aggregation_time"});
  read_sample(sample, s.material, s.sample);
  const TableReader program =
      reader("program", {"type", "P_star", "P_over_KN", "P", "P_star_max", "P_over_KN_max", "P_max", "steps_per_decade",
                         "decompress", "decompression_steps_per_decade", "cycles", "max_time", "on_failure", "moduli",
                         "moduli_geometric"});
  read_program(program, s.material, s.grains, s.program);
  if (s.material.f0 == 0 && s.program.pressure == 0)
    program.fail(
        "a cohesionless scene (material.F0 = 0) needs a pressure P > 0, which sets its "
        "time scale T0 = sqrt(m / P)");
  read_numerics(reader("numerics", {"dt_fraction", "skin", "inertia_number", "cell_mass", "cell_damping", "check_every",
                                    "local_damping", "local_damping_settle_time"}),
                s.material, s.grains, s.numerics);
  check_cell_holds_cutoff(sample, s);
  read_equilibrium(reader("equilibrium", {"force", "moment", "stress", "kinetic"}), s.equilibrium);
  read_output(reader("output", {"directory", "timeseries_every", "progress_seconds", "render", "render_width"}),
              s.output);
  read_analysis(reader("analysis", {"at_end", "mesh_per_a", "supersampling", "histogram_bins"}), s.analysis);
  return s;
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(fmt::format("cannot read scene file '{}'", path));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(fmt::format("cannot read scene file '{}'", path));
  return parse_scene(text.str(), path);
}

ContactParams Scene::contact_params() const {
  ContactParams p;
  p.k_n = material.k_n;
  p.k_t = tangential_stiffness(material);
  p.k_r = rolling_stiffness(material, grains);
  p.mu = material.mu;
  p.mu_r = material.mu_r;
  p.f0 = material.f0;
  p.d0 = material.d0;
  p.zeta = damping_ratio(material.e_n);
  p.zeta_t = material.tangential_damping;
  p.zeta_r = material.rolling_damping;
  return p;
}

double Scene::m_min() const {
  const double ratio = grains.d_min / grains.d_max;
  return grains.mass_max * ratio * ratio;
}

double Scene::time_step() const { return numerics.dt_fraction * std::sqrt(m_min() / material.k_n); }

double Scene::inertial_time() const {
  if (material.f0 > 0) return std::sqrt(grains.d_max * grains.mass_max / material.f0);
  if (program.pressure > 0) return std::sqrt(grains.mass_max / program.pressure);
  throw SceneError(
      fmt::format("scene {}: a cohesionless scene (material.F0 = 0) needs a pressure P > 0 for T0", source));
}

const char* sample_type_name(SampleType t) {
  switch (t) {
    case SampleType::type1: return "type1";
    case SampleType::type2: return "type2";
    default: return "cohesionless";
  }
}

double Scene::reduced_pressure(double p) const {
  return material.f0 > 0 ? p * grains.d_max / material.f0 : p / material.k_n;
}

const char* Scene::pressure_name() const { return material.f0 > 0 ? "P*" : "P/K_N"; }

double Scene::inertial_time_at(double p) const {
  if (material.f0 > 0) return inertial_time();
  if (p > 0) return std::sqrt(grains.mass_max / p);
  return inertial_time();
}

double Scene::force_scale() const { return force_scale(program.pressure); }

double Scene::force_scale(double p) const { return std::max(material.f0, p * grains.d_max); }

double Scene::zero_force(double p) const { return equilibrium.force * force_scale(p); }

// Modes of one contact between two of the lightest disks (m, I = m d_min^2 / 8, R = d_min / 2):
// normal, tangential with the rotations (1/m_eff = 2/m + 2 R^2/I = 6/m) and rolling, each with
// the damping ratio of its dashpot; divided by sqrt(3) for up to ~6 contacts per disk. The
// critical step of velocity Verlet with a dashpot fed the half-step velocity (the tangential
// and rolling ones) is 2 (sqrt(1 + zeta^2) - zeta) / omega. The normal dashpot reads the velocity
// predicted at the end of the step, v + dt a: the amplification matrix then has the real
// eigenvalue -1 at (omega dt)^2 + 8 zeta (omega dt) = 4, i.e. zeta counts twice.
double stable_dt_fraction(const MaterialSpec& material, const GrainsSpec& grains) {
  const double ratio = grains.d_min / grains.d_max;
  const double m = grains.mass_max * ratio * ratio;
  const double inertia = m * grains.d_min * grains.d_min / 8.0;
  const double radius = grains.d_min / 2.0;
  auto critical = [](double omega, double zeta) { return 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / omega; };
  double dt = critical(std::sqrt(2.0 * material.k_n / m), 2.0 * damping_ratio(material.e_n));
  const double inv_m_t = 2.0 / m + 2.0 * radius * radius / inertia;
  // alpha_t = 2 zeta_t sqrt(m_ij K_T) with m_ij = m / 2 acts on a mode of mass m / 6: its damping
  // ratio is sqrt(3) zeta_t.
  dt = std::min(
      dt, critical(std::sqrt(tangential_stiffness(material) * inv_m_t), std::sqrt(3.0) * material.tangential_damping));
  const double k_r = rolling_stiffness(material, grains);
  if (material.mu_r > 0 && k_r > 0)
    dt = std::min(dt, critical(std::sqrt(2.0 * k_r / inertia), material.rolling_damping));
  return dt / std::sqrt(3.0) / std::sqrt(m / material.k_n);
}

}  // namespace cohdem
