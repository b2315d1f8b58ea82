// Scene parsing and validation with toml++. Every rule of scene.hpp is checked here, once, so
// the rest of the engine can trust a Scene; see docs/SCENES.md for the keys and their ranges.
#include "host/scene/scene.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <utility>

#include "host/scene/read_path.hpp"
#include "host/scene/table_reader.hpp"

namespace cohdem {
namespace {

using namespace scene_detail;

constexpr double kPi = 3.14159265358979323846;

double mean_square_diameter(const GrainsSpec& g) {  // diameters uniform in [d_min, d_max]
  const double a = g.d_max, b = g.d_min;
  return (a * a + a * b + b * b) / 3.0;
}

constexpr double kHexagonalPacking = 0.9069;  // pi / (2 sqrt 3): no disk packing is denser
constexpr int kMaxDisks = 100000000;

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

// Modes of one contact between two of the lightest disks (m, I = m d_min^2 / 8, R = d_min / 2):
// normal, tangential with the rotations (1/m_eff = 2/m + 2 R^2/I = 6/m) and rolling, each with
// the damping ratio of its dashpot; divided by sqrt(3) for up to ~6 contacts per disk. The
// critical step of velocity Verlet with a dashpot fed the half-step velocity (the tangential
// and rolling ones) is 2 (sqrt(1 + zeta^2) - zeta) / omega. The normal dashpot reads the velocity
// predicted at the end of the step, v + dt a: the amplification matrix then has the real
// eigenvalue -1 at (omega dt)^2 + 8 zeta (omega dt) = 4, i.e. zeta counts twice. The frequencies
// are taken in units of sqrt(K_N / m), so that only ratios of the stiffnesses enter.
struct StabilityEstimate {
  double fraction;  // in units of sqrt(m_min / K_N)
  const char* key;  // the key of the mode that sets it
};
StabilityEstimate stability_estimate(const MaterialSpec& material, const GrainsSpec& grains) {
  const double k_n = material.k_n;
  auto critical = [](double omega, double zeta) { return 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / omega; };
  StabilityEstimate e{critical(std::sqrt(2.0), 2.0 * damping_ratio(material.e_n)), "material.K_N"};
  // m / m_eff = 2 + 2 R^2 m / I = 6; alpha_t = 2 zeta_t sqrt(m_ij K_T) with m_ij = m / 2 acts on a
  // mode of mass m / 6: its damping ratio is sqrt(3) zeta_t.
  const double tangential =
      critical(std::sqrt(6.0 * tangential_stiffness(material) / k_n), std::sqrt(3.0) * material.tangential_damping);
  if (tangential < e.fraction) e = {tangential, "material.K_T"};
  const double k_r = rolling_stiffness(material, grains);
  if (material.mu_r > 0 && k_r > 0) {
    // 2 K_R / I in units of K_N / m: 16 K_R / (K_N d_min^2).
    const double rolling =
        critical(std::sqrt(16.0 * (k_r / k_n) / (grains.d_min * grains.d_min)), material.rolling_damping);
    if (rolling < e.fraction) e = {rolling, "material.K_R"};
  }
  e.fraction /= std::sqrt(3.0);
  return e;
}

void read_material(const TableReader& r, MaterialSpec& m) {
  r.magnitude("K_N", m.k_n, false);
  r.magnitude("K_T", m.k_t, false);
  r.magnitude("K_R", m.k_r, true);
  r.non_negative("mu", m.mu);
  r.magnitude("mu_R", m.mu_r, true);
  if (r.number("e_N", m.e_n)) r.require(m.e_n > 0 && m.e_n <= 1, "e_N", m.e_n, "(0, 1]");
  if (r.number("tangential_damping", m.tangential_damping)) {
    r.require(m.tangential_damping >= 0 && m.tangential_damping <= 1, "tangential_damping", m.tangential_damping,
              "[0, 1]");
  }
  if (r.number("rolling_damping", m.rolling_damping)) {
    r.require(m.rolling_damping >= 0 && m.rolling_damping <= 1, "rolling_damping", m.rolling_damping, "[0, 1]");
  }
  r.magnitude("F0", m.f0, true);
  r.magnitude("D0", m.d0, true);
  r.require(m.f0 == 0 || m.d0 > 0, "D0", m.d0, "[1e-100, 1e+100] when F0 > 0");
}

void read_grains(const TableReader& r, GrainsSpec& g) {
  r.magnitude("d_max", g.d_max, false);
  r.magnitude("mass_max", g.mass_max, false);
  r.number("d_min", g.d_min);
  r.require(g.d_min >= g.d_max / kMaxMagnitude && g.d_min <= g.d_max, "d_min", g.d_min,
            fmt::format("[1e-100 grains.d_max, grains.d_max = {}]", g.d_max));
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
      // The same type twice would run the same seeds into the same run files.
      if (std::find(s.types.begin(), s.types.end() - 1, s.types.back()) != s.types.end() - 1)
        r.fail(
            fmt::format("sample.type lists \"{}\" twice: each type at most once (more samples of a type: "
                        "sample.samples, with seeds sample.seed, sample.seed + 1, ...)",
                        t));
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
  if (r.integer("N", n)) r.require(n >= 2 && n <= kMaxDisks, "N", n, fmt::format("[2, {}]", kMaxDisks));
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
  // Readings of MODEL.md section 6 that its text leaves open (docs/VALIDATION.md measures them):
  // the type-2 agitation with or without rotation, and a cohesionless gas that moves.
  std::string agitation = s.agitate_rotation ? "translation_rotation" : "translation";
  choose(r, "agitation", agitation, {"translation", "translation_rotation"});
  s.agitate_rotation = agitation == "translation_rotation";
  r.non_negative("gas_V0_over_VP", s.gas_v0);
  r.positive("aggregation_time", s.aggregation_time);
  // The disks of a LAMMPS data file instead of the hard-disk fluid (host/protocol/sample_file.hpp
  // reads and checks it); N, phi and the sweeps are then the file's, not the scene's.
  if (r.string("from", s.from)) {
    if (s.from.empty()) r.fail("sample.from = \"\" is out of range: allowed the path of a LAMMPS data file");
    for (const char* k : {"N", "phi", "mc_sweeps"})
      if (r.has(k)) r.fail(fmt::format("sample.{} is given with sample.from: the data file gives the disks", k));
  }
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
  const StabilityEstimate estimate = stability_estimate(m, g);
  const double limit = estimate.fraction;
  if (!std::isfinite(limit) || !(limit >= 1e-300))
    r.fail(
        fmt::format("the stability estimate of the explicit scheme is {} for material.K_N = {}, material.K_T = {}, "
                    "material.K_R = {} and grains.d_min = {} ({}): give stiffness ratios K_T / K_N and "
                    "K_R / (K_N d_min^2) of at most 1e+200",
                    limit, m.k_n, tangential_stiffness(m), rolling_stiffness(m, g), g.d_min, estimate.key));
  // Shown rounded down to 4 digits, so that the printed bound itself is accepted.
  const double digit = std::pow(10.0, std::floor(std::log10(limit)) - 3);
  r.require(n.dt_fraction > 0 && n.dt_fraction <= limit, "dt_fraction", n.dt_fraction,
            fmt::format("(0, {:.4g}]", std::floor(limit / digit) * digit),
            fmt::format("{}the stability estimate of the explicit scheme for this material and "
                        "these grains, set by {} = {:.4g} (docs/SCENES.md)",
                        given ? "" : "default value; ", estimate.key,
                        std::string(estimate.key) == "material.K_N"   ? m.k_n
                        : std::string(estimate.key) == "material.K_T" ? tangential_stiffness(m)
                                                                      : rolling_stiffness(m, g)));
  r.positive("skin", n.skin);
  r.positive("inertia_number", n.inertia_number);
  r.positive("cell_mass", n.cell_mass);
  std::string unit = n.cell_mass_per_sample ? "sample" : "F1_T0";
  choose(r, "cell_mass_unit", unit, {"F1_T0", "sample"});
  n.cell_mass_per_sample = unit == "sample";
  r.non_negative("cell_damping", n.cell_damping);
  r.count("check_every", n.check_every, 1);
  if (r.number("local_damping", n.local_damping))
    r.require(n.local_damping >= 0 && n.local_damping < 1, "local_damping", n.local_damping, "[0, 1)");
  r.non_negative("local_damping_settle_time", n.local_damping_settle_time);
}

// The neighbor list's nearest-image convention needs a cell at least twice the neighbor cutoff
// (d_max + D0 + skin) wide. The cell shrinks under compression, so N disks of the mean area must
// give that width even at the densest packing: too few disks are refused here, not mid-run. A
// cutoff that not even the most disks allowed satisfy names its own key.
void check_cell_holds_cutoff(const TableReader& sample, const TableReader& material, const TableReader& numerics,
                             const Scene& s) {
  const double a = s.grains.d_max;
  const double mean_area = kPi / 4.0 * mean_square_diameter(s.grains);
  const double d0 = s.material.f0 > 0 ? s.material.d0 : 0.0;
  const double cutoff = s.neighbor_cutoff();
  const double fewest = s.fewest_disks();
  if (!(fewest <= kMaxDisks)) {
    // The widest cutoff that kMaxDisks disks hold.
    const double widest = std::sqrt(kMaxDisks * mean_area / (4.0 * kHexagonalPacking));
    const std::string why = fmt::format(
        "the periodic cell must stay at least twice the neighbor cutoff d_max + D0 + skin = {:.4g} wide even at "
        "the densest packing (Phi = {}), and sample.N is at most {}",
        cutoff, kHexagonalPacking, kMaxDisks);
    if (s.numerics.skin * a >= d0 && widest > a + d0)
      numerics.require(false, "skin", s.numerics.skin,
                       fmt::format("(0, {:.4g}] for these grains and D0", (widest - a - d0) / a), why);
    material.require(
        false, "D0", s.material.d0,
        fmt::format("(0, {:.4g}] for these grains and skin", std::max(0.0, widest - a - s.numerics.skin * a)), why);
  }
  sample.require(s.sample.n >= fewest, "N", s.sample.n,
                 fmt::format("[{}, {}] for these grains, D0 and skin", fewest, kMaxDisks),
                 fmt::format("the periodic cell must stay at least twice the neighbor cutoff d_max + D0 + skin = "
                             "{:.4g} wide even at the densest packing (Phi = {})",
                             cutoff, kHexagonalPacking));
}

// Bounds on the scales derived from several keys (docs/SCENES.md, "Derived scales"), so that a
// scene that passes --check has a time step, time budgets in steps and a cell motion that a run
// can carry out.
constexpr double kMaxStepsPerState = 1e13;  // time steps in a state's budget (and the aggregation's)
constexpr double kMaxStepOverT0 = 0.1;      // dt / T0: T0 spans at least 10 time steps
constexpr double kMaxStrainPerStep = 0.01;  // I_a dt / T0: the strain-rate cap over one step
constexpr double kMaxGasOverlap = 0.1;      // a cohesionless gas's collisions, rms overlap over a

struct Readers {
  const TableReader& material;
  const TableReader& sample;
  const TableReader& program;
  const TableReader& numerics;
  const TableReader& equilibrium;
};

void check_derived_scales(const Readers& r, const Scene& s) {
  const MaterialSpec& m = s.material;
  const ProgramSpec& p = s.program;
  const NumericsSpec& n = s.numerics;
  const double a = s.grains.d_max, mass = s.grains.mass_max;
  const double unit = std::sqrt(s.m_min() / m.k_n);  // sqrt(m_min / K_N), finite by the magnitudes
  const double dt = s.time_step();
  // The pressure keys, for the messages of a cohesionless scene whose T0 follows P.
  const char* start_key = r.program.has("P_over_KN") ? "P_over_KN" : r.program.has("P") ? "P" : "P_star";
  const std::string top_key = std::string(start_key) + "_max";
  const bool top_given = r.program.has(top_key.c_str());
  const double scale = std::string(start_key) == "P_star"      ? m.f0 / a
                       : std::string(start_key) == "P_over_KN" ? m.k_n
                                                               : 1.0;
  const double top = std::max(p.max_pressure, p.pressure);
  // T0 is longest at the lowest pressure and shortest at the highest (equal when F0 > 0).
  const double t0_long = s.inertial_time_at(p.pressure), t0_short = s.inertial_time_at(top);
  const std::string t0_text =
      m.f0 > 0 ? fmt::format("T0 = sqrt(a m / F0) = {:.4g} with material.F0 = {}", t0_long, m.f0)
               : fmt::format("T0 = sqrt(m / P) = {:.4g} at program.{} = {}", t0_long, start_key, p.pressure / scale);

  // The time step resolves T0.
  if (!(dt <= kMaxStepOverT0 * t0_short)) {
    const double ratio = dt / t0_short;
    if (m.f0 > 0) {
      const double f0_max = a * mass * std::pow(kMaxStepOverT0 / dt, 2);
      r.material.require(
          false, "F0", m.f0,
          fmt::format("[0, {:.4g}] for material.K_N = {}, numerics.dt_fraction = {} and these grains", f0_max, m.k_n,
                      n.dt_fraction),
          fmt::format("the time step dt = {:.4g} would be {:.3g} T0 (T0 = sqrt(a m / F0) = {:.4g}), at most "
                      "{} T0; kappa = a K_N / F0 = {:.3g} must be at least {:.3g}",
                      dt, ratio, t0_short, kMaxStepOverT0, a * m.k_n / m.f0, a * m.k_n / f0_max));
    }
    const double p_max = mass * std::pow(kMaxStepOverT0 / dt, 2);
    const std::string key = top_given ? top_key : std::string(start_key);
    r.program.require(
        false, key.c_str(), top / scale,
        fmt::format("at most {:.4g} for material.K_N = {}, numerics.dt_fraction = {} and these grains", p_max / scale,
                    m.k_n, n.dt_fraction),
        fmt::format("a cohesionless scene's T0 = sqrt(m / P) = {:.4g} at that pressure would span only {:.3g} time "
                    "steps dt = {:.4g}, at least {:g}",
                    t0_short, 1 / ratio, dt, 1 / kMaxStepOverT0));
  }
  // The strain-rate cap over one step.
  const double strain = n.inertia_number * dt / t0_short;
  r.numerics.require(strain <= kMaxStrainPerStep, "inertia_number", n.inertia_number,
                     fmt::format("(0, {:.4g}] for this time step", kMaxStrainPerStep * t0_short / dt),
                     fmt::format("the strain-rate cap I_a / T0 would change the cell by {:.3g} in one time step dt = "
                                 "{:.4g}, at most {}",
                                 strain, dt, kMaxStrainPerStep));
  // Budgets in time steps.
  const double fewest_fraction = p.max_time * t0_long / (kMaxStepsPerState * unit);
  r.numerics.require(
      dt >= 1e-300, "dt_fraction", n.dt_fraction,
      fmt::format("[{:.4g}, {:.4g}] for this budget", fewest_fraction, stable_dt_fraction(m, s.grains)),
      fmt::format("the time step dt = dt_fraction sqrt(m_min / K_N) = {:.4g} must be a normal number above zero "
                  "and program.max_time = {} T0 ({}) at most {:g} steps",
                  dt, p.max_time, t0_text, kMaxStepsPerState));
  const double steps = p.max_time * t0_long / dt;
  if (!(steps <= kMaxStepsPerState)) {
    // A larger dt_fraction helps only within the stability estimate.
    const std::string or_dt = fewest_fraction <= stable_dt_fraction(m, s.grains)
                                  ? fmt::format(", or a numerics.dt_fraction of at least {:.4g}", fewest_fraction)
                                  : std::string();
    r.program.require(false, "max_time", p.max_time,
                      fmt::format("(0, {:.4g}] T0 for this time step", kMaxStepsPerState * dt / t0_long),
                      fmt::format("{} time steps per state of dt = dt_fraction sqrt(m_min / K_N) = {:.4g} "
                                  "(numerics.dt_fraction = {}, material.K_N = {}), {}; at most {:g} steps: give a "
                                  "smaller program.max_time{}",
                                  std::isfinite(steps) ? fmt::format("{:.3g}", steps) : "over 1e+308", dt,
                                  n.dt_fraction, m.k_n, t0_text, kMaxStepsPerState, or_dt));
  }
  const auto prepares = [&](SampleType t) {
    return std::find(s.sample.types.begin(), s.sample.types.end(), t) != s.sample.types.end();
  };
  const bool type2 = prepares(SampleType::type2);
  const double aggregation_steps = s.sample.aggregation_time * t0_long / dt;
  if (type2 && !(aggregation_steps <= kMaxStepsPerState))
    r.sample.require(
        false, "aggregation_time", s.sample.aggregation_time,
        fmt::format("(0, {:.4g}] T0 for this time step", kMaxStepsPerState * dt / t0_long),
        fmt::format("{} time steps of dt = {:.4g}, {}; at most {:g} steps",
                    std::isfinite(aggregation_steps) ? fmt::format("{:.3g}", aggregation_steps) : "over 1e+308", dt,
                    t0_text, kMaxStepsPerState));
  // A moving cohesionless gas: two disks that meet at the rms relative velocity overlap by
  // V0 sqrt(m / K_N) = gas_V0_over_VP a sqrt(P / K_N); a contact law for small overlaps asks that
  // this stay below 0.1 a.
  const bool cohesionless = prepares(SampleType::cohesionless);
  const double gas_overlap = s.sample.gas_v0 * std::sqrt(p.pressure / m.k_n);
  if (cohesionless && !(gas_overlap <= kMaxGasOverlap))
    r.sample.require(false, "gas_V0_over_VP", s.sample.gas_v0,
                     fmt::format("[0, {:.4g}] at program.{} = {}", kMaxGasOverlap / std::sqrt(p.pressure / m.k_n),
                                 start_key, p.pressure / scale),
                     fmt::format("two disks of the gas meeting at its rms velocity would overlap by {:.3g} a, at most "
                                 "{} a",
                                 gas_overlap, kMaxGasOverlap));
  // The cell's inertia, damping and the damping gate's time at every pressure of the program.
  const double lo = 1e-300, hi = 1e300;
  double mass_unit_lo = hi, mass_unit_hi = 0;
  for (double pressure : {p.pressure, top}) {
    const double t0 = s.inertial_time_at(pressure);
    // "sample": N disks of the mean mass, m <d^2> / a^2.
    const double u = n.cell_mass_per_sample ? s.sample.n * s.grains.mass_max * mean_square_diameter(s.grains) / (a * a)
                                            : s.force_scale(pressure) / a * t0 * t0;
    mass_unit_lo = std::min(mass_unit_lo, u);
    mass_unit_hi = std::max(mass_unit_hi, u);
  }
  const double cell_mass_lo = lo / mass_unit_lo, cell_mass_hi = hi / mass_unit_hi;
  r.numerics.require(n.cell_mass >= cell_mass_lo && n.cell_mass <= cell_mass_hi, "cell_mass", n.cell_mass,
                     fmt::format("[{:.4g}, {:.4g}] for these pressures", cell_mass_lo, cell_mass_hi),
                     n.cell_mass_per_sample
                         ? "the cell's mass, cell_mass times the sample's mass, must be a finite number above zero"
                         : "the cell's mass, cell_mass (F1 / a) T0^2, must be a finite number above zero at every "
                           "pressure");
  r.numerics.require(n.cell_damping / t0_short <= hi, "cell_damping", n.cell_damping,
                     fmt::format("[0, {:.4g}]", hi * t0_short), "cell_damping / T0 must be finite");
  r.numerics.require(n.local_damping_settle_time * t0_long <= hi, "local_damping_settle_time",
                     n.local_damping_settle_time, fmt::format("[0, {:.4g}]", hi / t0_long),
                     "local_damping_settle_time T0 must be finite");
  // Tolerances, times their scales: finite.
  const double f1 = s.force_scale(top);
  const struct {
    const char* key;
    double value, scale;
  } tolerances[] = {{"force", s.equilibrium.force, f1},
                    {"moment", s.equilibrium.moment, f1 * a},
                    {"stress", s.equilibrium.stress, f1 / a},
                    {"kinetic", s.equilibrium.kinetic, f1 * a}};
  for (const auto& t : tolerances)
    r.equilibrium.require(t.value * t.scale <= hi, t.key, t.value, fmt::format("(0, {:.4g}]", hi / t.scale),
                          "the tolerance times its scale (F1, F1 a, F1 / a) must be finite");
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
  // The force-network picture keeps margins of at least 12 pixels around the cell
  // (host/pictures/network_picture.cpp): 25 pixels leave it one.
  r.count("render_width", o.render_width, 25, 16384);
}

constexpr double kMaxMeshPerA = 1024;

void read_analysis(const TableReader& r, AnalysisSpec& a) {
  r.boolean("at_end", a.at_end);
  if (r.number("mesh_per_a", a.mesh_per_a))
    r.require(a.mesh_per_a > 0 && a.mesh_per_a <= kMaxMeshPerA, "mesh_per_a", a.mesh_per_a,
              fmt::format("(0, {:g}]", kMaxMeshPerA), "the mesh's cost grows as its square");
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
  static constexpr const char* kTables[] = {"material", "grains",      "sample", "program", "path",
                                            "numerics", "equilibrium", "output", "analysis"};
  for (auto&& [key, node] : root) {
    bool known = false;
    for (const char* t : kTables) known = known || key.str() == t;
    if (!known)
      throw SceneError(
          fmt::format("scene {}: unknown {} '{}' (allowed tables: [material] [grains] [sample] [program] "
                      "[path] [numerics] [equilibrium] [output] [analysis])",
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
  const TableReader material = reader(
      "material", {"K_N", "K_T", "K_R", "mu", "mu_R", "e_N", "tangential_damping", "rolling_damping", "F0", "D0"});
  read_material(material, s.material);
  read_grains(reader("grains", {"d_max", "d_min", "mass_max"}), s.grains);
  s.material.k_t = tangential_stiffness(s.material);
  s.material.k_r = rolling_stiffness(s.material, s.grains);
  const TableReader sample = reader("sample", {"type", "N", "phi", "seed", "samples", "mc_sweeps", "V0_over_Vstar",
                                               "agitation", "gas_V0_over_VP", "aggregation_time", "from"});
  read_sample(sample, s.material, s.sample);
  const TableReader program =
      reader("program", {"type", "P_star", "P_over_KN", "P", "P_star_max", "P_over_KN_max", "P_max", "steps_per_decade",
                         "decompress", "decompression_steps_per_decade", "cycles", "max_time", "on_failure", "moduli",
                         "moduli_geometric"});
  const TableReader numerics =
      reader("numerics", {"dt_fraction", "skin", "inertia_number", "cell_mass", "cell_mass_unit", "cell_damping",
                          "check_every", "local_damping", "local_damping_settle_time"});
  read_numerics(numerics, s.material, s.grains, s.numerics);
  check_cell_holds_cutoff(sample, material, numerics, s);
  read_program(program, s.material, s.grains, s.program);
  if (s.material.f0 == 0 && s.program.pressure == 0)
    program.fail(
        "a cohesionless scene (material.F0 = 0) needs a pressure P > 0, which sets its "
        "time scale T0 = sqrt(m / P)");
  if (root.contains("path")) {
    const std::string unit = program.has("P_over_KN") ? "P_over_KN" : program.has("P") ? "P" : "P_star";
    const double scale = unit == "P_star" ? s.material.f0 / s.grains.d_max : unit == "P_over_KN" ? s.material.k_n : 1.0;
    read_path(reader("path", {"type", "at", "OCR", "step", "max", "eta", "cycles", "directions", "failure_strain"}),
              s.program, unit, scale, s.path);
  }
  const TableReader equilibrium = reader("equilibrium", {"force", "moment", "stress", "kinetic"});
  read_equilibrium(equilibrium, s.equilibrium);
  check_derived_scales({material, sample, program, numerics, equilibrium}, s);
  read_output(reader("output", {"directory", "timeseries_every", "progress_seconds", "render", "render_width"}),
              s.output);
  read_analysis(reader("analysis", {"at_end", "mesh_per_a", "supersampling", "histogram_bins"}), s.analysis);
  return s;
}

Scene load_scene(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw SceneError(fmt::format("scene file '{}' is a folder, not a file", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(fmt::format("cannot read scene file '{}'", path));
  // A scene is a short text; a device or a pipe that never ends (/dev/zero) is refused once it
  // has given more than any scene holds.
  constexpr std::size_t kMaxSceneBytes = std::size_t(16) << 20;
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, std::size_t(in.gcount()));
    if (text.size() > kMaxSceneBytes)
      throw SceneError(fmt::format("scene file '{}' is larger than 16 MiB: no scene is that long", path));
  }
  if (in.bad()) throw SceneError(fmt::format("cannot read scene file '{}'", path));
  return parse_scene(text, path);
}

namespace {

// The parameters the scene derives (the DERIVED rows of kernels/contact_param_table.hpp), one
// function each, named after the member.
double derived_k_t(const Scene& s) { return tangential_stiffness(s.material); }
double derived_k_r(const Scene& s) { return rolling_stiffness(s.material, s.grains); }
double derived_zeta(const Scene& s) { return damping_ratio(s.material.e_n); }

}  // namespace

ContactParams Scene::contact_params() const {
  ContactParams p;
#define COHDEM_PARAM_COPIED(member, default_value, scene_key, material_member) p.member = material.material_member;
#define COHDEM_PARAM_DERIVED(member, default_value, scene_key) p.member = derived_##member(*this);
  COHDEM_CONTACT_PARAMS(COHDEM_PARAM_COPIED, COHDEM_PARAM_DERIVED)
#undef COHDEM_PARAM_COPIED
#undef COHDEM_PARAM_DERIVED
  return p;
}

double Scene::m_min() const {
  const double ratio = grains.d_min / grains.d_max;
  return grains.mass_max * ratio * ratio;
}

double Scene::neighbor_cutoff() const {
  return grains.d_max + (material.f0 > 0 ? material.d0 : 0.0) + numerics.skin * grains.d_max;
}

double Scene::fewest_disks() const {
  const double mean_area = kPi / 4.0 * mean_square_diameter(grains);
  const double cutoff = neighbor_cutoff();
  return std::ceil(kHexagonalPacking * 4.0 * cutoff * cutoff / mean_area);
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

double stable_dt_fraction(const MaterialSpec& material, const GrainsSpec& grains) {
  return stability_estimate(material, grains).fraction;
}

}  // namespace cohdem
