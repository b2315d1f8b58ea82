#include "host/protocol/loading_program.hpp"

#include <fmt/format.h>

#include <cmath>

namespace cohdem {
namespace {

// P0 10^(k/n) for k = 1, 2, ... while at most `top`, with 1% slack for nominal tops: 13.33
// admits 0.01 10^(25/8) = 13.335, and 1.33e-3 admits 1e-5 10^(17/8) = 1.334e-3.
std::vector<double> rising(double p0, double top, int per_decade) {
  std::vector<double> out;
  if (!(p0 > 0.0)) return out;  // a program at P = 0 is that one state (the scene bounds the rest)
  for (int k = 1;; ++k) {
    const double p = p0 * std::pow(10.0, double(k) / per_decade);
    if (p > top * 1.01) break;
    out.push_back(p);
  }
  return out;
}

// From `from` down to p0 (excluded from, included p0): the rising grid reversed when the step
// sizes agree, else from 10^(-k/m) and a last step to p0.
std::vector<double> falling(double p0, double from, int up_per_decade, int down_per_decade) {
  std::vector<double> out;
  if (up_per_decade == down_per_decade) {
    std::vector<double> up = rising(p0, from, up_per_decade);
    up.insert(up.begin(), p0);
    for (int k = int(up.size()) - 1; k >= 0; --k)
      if (up[k] < from * (1.0 - 1e-9)) out.push_back(up[k]);
    return out;
  }
  for (int k = 1;; ++k) {
    const double p = from * std::pow(10.0, -double(k) / down_per_decade);
    if (p <= p0 * (1.0 + 1e-9)) break;
    out.push_back(p);
  }
  out.push_back(p0);
  return out;
}

}  // namespace

std::vector<Stage> sample_plan(const Scene& scene, SampleType type) {
  const ProgramSpec& prog = scene.program;
  auto relax = [&](double p, Branch branch) {
    Stage s;
    s.kind = Stage::Kind::relax;
    s.pressure = p;
    s.branch = branch;
    s.label = fmt::format("{} {}={:.4g}", branch_name(branch), scene.pressure_name(), scene.reduced_pressure(p));
    return s;
  };
  std::vector<Stage> plan;
  plan.push_back(Stage{Stage::Kind::fluid, 0.0, Branch::preparation,
                       scene.sample.from.empty() ? "hard-disk fluid" : "from LAMMPS data"});
  if (type == SampleType::type2) {
    plan.push_back(Stage{Stage::Kind::aggregate, 0.0, Branch::preparation, "aggregated"});
    if (prog.pressure > 0) plan.push_back(relax(0.0, Branch::preparation));
  }
  plan.push_back(relax(prog.pressure, Branch::compression));

  const std::vector<double> up = rising(prog.pressure, prog.max_pressure, prog.steps_per_decade);
  size_t next_cycle = 0;
  for (double p : up) {
    plan.push_back(relax(p, Branch::compression));
    if (next_cycle < prog.cycles.size() && p >= prog.cycles[next_cycle] * (1.0 - 1e-9)) {
      ++next_cycle;
      for (double q : falling(prog.pressure, p, prog.steps_per_decade, prog.decompression_steps_per_decade))
        plan.push_back(relax(q, Branch::unload));
      for (double q : rising(prog.pressure, p, prog.steps_per_decade)) plan.push_back(relax(q, Branch::reload));
    }
  }
  if (prog.decompress && !up.empty()) {
    for (double q : falling(prog.pressure, up.back(), prog.steps_per_decade, prog.decompression_steps_per_decade))
      plan.push_back(relax(q, Branch::decompression));
  }
  return plan;
}

int first_program_stage(const std::vector<Stage>& plan) {
  for (int k = 0; k < int(plan.size()); ++k)
    if (plan[k].branch == Branch::compression) return k;
  return int(plan.size());
}

}  // namespace cohdem
