#pragma once
// [path]: a stress path from states of the isotropic program, stepwise through equilibrium
// states (docs/SCENES.md, "[path]"). It starts from the program's last state, or from each
// compression state at the pressures `at`, at the isotropic stress p0 (that state's pressure, or
// that divided by the overconsolidation ratio after an isotropic unloading to it); after each
// such path the program goes on from the state it started from. Stresses are compressive-positive, with p = (sigma_11 + sigma_22) / 2 and
// q = (sigma_22 - sigma_11) / 2; every path value is in units of p0.
#include <vector>

namespace cohdem {

struct PathSpec {
  enum class Type {
    none,          // no [path]: the isotropic program only
    biaxial,       // sigma_11 = p0 held, sigma_22 = p0 + 2 x: q = x, p = p0 + x
    constant_p,    // p = p0 held, q = x
    simple_shear,  // L1 held (no lateral strain), sigma_22 = p0 held, sigma_12 = x
    proportional,  // q = eta p, p = p0 + x from x = 0 (a jump to q = eta p0 first)
    probe,         // one path per direction theta: p = p0 + x cos(theta), q = x sin(theta)
  };
  Type type = Type::none;
  // [path] at (the program's pressure unit): consolidation pressures, increasing, in the
  // program's range; absolute here. Empty: the program's last state only.
  std::vector<double> at;
  double ocr = 1.0;       // [path] OCR >= 1: isotropic unloading to p0 = P_end / OCR first
  double step = 0.05;     // [path] step > 0: the increment of x per state, units of p0
  double max = 1.0;       // [path] max >= step: the last x, units of p0
  double eta = 0.0;       // [path] eta (proportional): q / p, in (-1, 1)
  std::vector<double> cycles;  // [path] cycles: at these x, unload to x = 0 and reload
  // [path] directions (probe): angles theta in degrees in the (p, q) plane, in [0, 360).
  std::vector<double> directions = {0, 30, 60, 90, 120, 150, 180};
  // [path] failure_strain > 0: a state whose strain from the state before it passes this value
  // has failed (no equilibrium at that stress): its path ends there, the sample goes on.
  double failure_strain = 0.1;
};

const char* path_type_name(PathSpec::Type t);  // "none", "biaxial", ...

}  // namespace cohdem
