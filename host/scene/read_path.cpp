#include "host/scene/read_path.hpp"

#include <algorithm>
#include <cmath>

namespace cohdem {

const char* path_type_name(PathSpec::Type t) {
  switch (t) {
    case PathSpec::Type::biaxial: return "biaxial";
    case PathSpec::Type::constant_p: return "constant_p";
    case PathSpec::Type::simple_shear: return "simple_shear";
    case PathSpec::Type::proportional: return "proportional";
    case PathSpec::Type::probe: return "probe";
    default: return "none";
  }
}

namespace scene_detail {
namespace {

// A path holds at most this many states in all (the program's branches have the same bound),
// and its values at most this many p0: stresses that stay far from any overflow.
constexpr double kMaxPathStates = 100000;
constexpr double kMaxPathValue = 1e6;

// The keys that only some types read; given with another type they are refused, not ignored.
void refuse_unless(const TableReader& r, const char* key, bool applies, const char* types) {
  if (r.has(key) && !applies) r.fail(fmt::format("{} applies to path.type = {} only", r.full(key), types));
}

}  // namespace

void read_path(const TableReader& r, const ProgramSpec& program, const std::string& unit, double scale,
               PathSpec& path) {
  if (!r.has("type")) {
    r.fail(
        "[path] is given without path.type: allowed \"biaxial\" | \"constant_p\" | \"simple_shear\" | "
        "\"proportional\" | \"probe\"");
  }
  std::string type;
  choose(r, "type", type, {"biaxial", "constant_p", "simple_shear", "proportional", "probe"});
  for (PathSpec::Type t : {PathSpec::Type::biaxial, PathSpec::Type::constant_p, PathSpec::Type::simple_shear,
                           PathSpec::Type::proportional, PathSpec::Type::probe})
    if (type == path_type_name(t)) path.type = t;
  const bool probe = path.type == PathSpec::Type::probe;
  const bool proportional = path.type == PathSpec::Type::proportional;
  refuse_unless(r, "eta", proportional, "\"proportional\"");
  refuse_unless(r, "directions", probe, "\"probe\"");
  if (probe && r.has("cycles"))
    r.fail("path.cycles does not apply to path.type = \"probe\": each probe direction ends at failure");

  // The path's values are in units of p0, the pressure of the state it starts from over OCR: it
  // must be > 0, and no lower than the program's start (the scales checked for the program,
  // T0, F1 and the cell's inertia, then cover the path's).
  const bool decompressed = program.decompress && program.max_pressure > program.pressure;
  double lowest = decompressed ? program.pressure : program.max_pressure;  // of the states it starts from
  std::vector<double> at;
  if (r.numbers("at", at)) {
    if (at.empty()) r.fail("path.at = [] is out of range: allowed at least one pressure (or no path.at)");
    double previous = 0;
    for (double v : at) {
      r.require(v > previous && v >= program.pressure / scale && v <= program.max_pressure / scale, "at", v,
                fmt::format("increasing values in [program.{} = {}, the top {}]", unit, program.pressure / scale,
                            program.max_pressure / scale),
                "each is a state of the compression, the first at or above it");
      previous = v;
      path.at.push_back(v * scale);
    }
    lowest = path.at.front();
  }
  if (!(lowest > 0))
    r.fail("a [path] needs to start from a pressure > 0: its values are in units of that pressure");
  if (r.number("OCR", path.ocr))
    r.require(path.ocr >= 1 && lowest / path.ocr >= program.pressure, "OCR", path.ocr,
              fmt::format("[1, {:.6g}]", lowest / program.pressure),
              "the unloading ends at p0 = (the pressure it starts from) / OCR, no lower than the program's start");
  r.positive("step", path.step);
  if (r.number("max", path.max))
    r.require(path.max >= path.step && path.max <= kMaxPathValue, "max", path.max,
              fmt::format("[path.step = {}, {:g}]", path.step, kMaxPathValue));
  else if (path.max < path.step)
    r.fail(fmt::format("path.step = {} exceeds path.max = {} (the default): give path.max", path.step, path.max));
  if (r.number("eta", path.eta))
    r.require(std::abs(path.eta) < 1, "eta", path.eta, "(-1, 1)", "q / p, both principal stresses compressive");
  std::vector<double> cycles;
  if (r.numbers("cycles", cycles)) {
    double previous = 0;
    for (double c : cycles) {
      r.require(c > previous && c < path.max, "cycles", c, fmt::format("increasing values in (0, path.max = {})", path.max),
                "each cycle unloads from that value to 0 and reloads past it");
      previous = c;
    }
    path.cycles = cycles;
  }
  if (r.numbers("directions", path.directions)) {
    if (path.directions.empty()) r.fail("path.directions = [] is out of range: allowed at least one direction");
    std::vector<double> sorted = path.directions;
    std::sort(sorted.begin(), sorted.end());
    for (size_t k = 0; k < sorted.size(); ++k) {
      r.require(sorted[k] >= 0 && sorted[k] < 360, "directions", sorted[k], "angles in degrees in [0, 360)");
      if (k > 0 && sorted[k] == sorted[k - 1])
        r.fail(fmt::format("path.directions gives {} twice: each direction once", sorted[k]));
    }
  }
  if (r.number("failure_strain", path.failure_strain))
    r.require(path.failure_strain > 0 && path.failure_strain <= 1, "failure_strain", path.failure_strain, "(0, 1]");

  const double per_path = std::floor(path.max / path.step * (1 + 1e-9)) + 1;
  const double states = (probe ? per_path * path.directions.size() : per_path * (1 + 2 * path.cycles.size())) *
                        std::max<size_t>(1, path.at.size());
  if (states > kMaxPathStates)
    r.fail(fmt::format("path.step = {} to path.max = {} makes {:.3g} states: allowed at most {:g}", path.step,
                       path.max, states, kMaxPathStates));
}

}  // namespace scene_detail
}  // namespace cohdem
