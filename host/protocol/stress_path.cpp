#include "host/protocol/stress_path.hpp"

#include <fmt/format.h>

#include <cmath>

namespace cohdem {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

// 1, 2, ... steps up to max, with slack for a max that is a whole number of steps in decimal.
int steps_to(double max, double step) { return int(std::floor(max / step * (1 + 1e-9))); }

// The label's value: what x is for this type of path.
std::string value_label(const PathSpec& path, double x, double theta) {
  switch (path.type) {
    case PathSpec::Type::simple_shear: return fmt::format("simple_shear tau/p0={:.4g}", x);
    case PathSpec::Type::proportional: return fmt::format("proportional eta={:.4g} p/p0={:.4g}", path.eta, 1 + x);
    case PathSpec::Type::probe: return fmt::format("theta={:g} r/p0={:.4g}", theta, x);
    default: return fmt::format("{} q/p0={:.4g}", path_type_name(path.type), x);
  }
}

}  // namespace

CellControlSettings path_control(const PathSpec& path, double p0, double x, double theta) {
  CellControlSettings c = CellControlSettings::isotropic(p0);  // sigma_11, sigma_22 imposed; no shear
  double p = p0, q = 0;
  switch (path.type) {
    case PathSpec::Type::biaxial: p = p0 * (1 + x), q = p0 * x; break;  // sigma_11 = p - q = p0
    case PathSpec::Type::constant_p: q = p0 * x; break;
    case PathSpec::Type::proportional: p = p0 * (1 + x), q = path.eta * p; break;
    case PathSpec::Type::probe:
      p = p0 * (1 + x * std::cos(theta * kDegree)), q = p0 * x * std::sin(theta * kDegree);
      break;
    case PathSpec::Type::simple_shear:
      // No lateral strain: L1 at rate 0, the normal stress sigma_22 = p0, the shear stress x p0.
      c.control[kCell11] = CellControlSettings::Control::rate;
      c.rate[kCell11] = 0;
      c.stress[kCell11] = 0;
      c.control[kCell12] = CellControlSettings::Control::stress;
      c.stress[kCell12] = p0 * x;
      return c;
    default: break;
  }
  c.stress[kCell11] = p - q;
  c.stress[kCell22] = p + q;
  return c;
}

void append_path_stages(const Scene& scene, double p0, std::vector<Stage>& plan) {
  const PathSpec& path = scene.path;
  if (path.type == PathSpec::Type::none) return;
  const int start = int(plan.size()) - 1;  // the path's start state
  const int steps = steps_to(path.max, path.step);
  const auto stage = [&](Branch branch, double x, double theta) {
    Stage s;
    s.kind = Stage::Kind::relax;
    s.branch = branch;
    s.on_path = true;
    s.control = path_control(path, p0, x, theta);
    s.pressure = s.control.stress_controlled(kCell11) ? 0.5 * (s.control.stress[kCell11] + s.control.stress[kCell22])
                                                      : s.control.stress[kCell22];
    s.scale_pressure = p0;
    s.x = x;
    s.theta = theta;
    s.label = fmt::format("{} {}", branch_name(branch), value_label(path, x, theta));
    return s;
  };

  if (path.type == PathSpec::Type::probe) {
    for (double theta : path.directions) {
      const size_t first = plan.size();
      for (int k = 1; k <= steps; ++k) plan.push_back(stage(Branch::probe, k * path.step, theta));
      plan[first].from = start;
      for (size_t j = first; j < plan.size(); ++j) plan[j].path_end = int(plan.size());
    }
    return;
  }
  // A proportional path first takes q = eta p at p0 (x = 0); the others start there.
  const int first_k = path.type == PathSpec::Type::proportional ? 0 : 1;
  const size_t first = plan.size();
  size_t next_cycle = 0;
  for (int k = first_k; k <= steps; ++k) {
    plan.push_back(stage(Branch::path, k * path.step, 0));
    if (next_cycle < path.cycles.size() && k * path.step >= path.cycles[next_cycle] * (1 - 1e-9)) {
      ++next_cycle;
      for (int j = k - 1; j >= 0; --j) plan.push_back(stage(Branch::path_unload, j * path.step, 0));
      for (int j = 1; j <= k; ++j) plan.push_back(stage(Branch::path_reload, j * path.step, 0));
    }
  }
  for (size_t j = first; j < plan.size(); ++j) plan[j].path_end = int(plan.size());
}

}  // namespace cohdem
