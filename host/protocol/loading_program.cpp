#include "host/protocol/loading_program.hpp"

#include <fmt/format.h>

#include <cmath>

#include "host/protocol/stress_path.hpp"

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
  const auto preparation = [](Stage::Kind kind, const char* label) {
    Stage s;
    s.kind = kind;
    s.label = label;
    return s;
  };
  std::vector<Stage> plan;
  plan.push_back(
      preparation(Stage::Kind::fluid, scene.sample.from.empty() ? "hard-disk fluid" : "from LAMMPS data"));
  if (type == SampleType::type2) {
    plan.push_back(preparation(Stage::Kind::aggregate, "aggregated"));
    if (prog.pressure > 0) plan.push_back(relax(0.0, Branch::preparation));
  }
  // A [path] from the state just planned: the isotropic unloading of an overconsolidated start,
  // then the path's stages; the program goes on from that state (the next stage's `from`).
  int resume_from = -1;
  const auto push = [&](Stage s) {
    if (resume_from >= 0) s.from = resume_from;
    resume_from = -1;
    plan.push_back(std::move(s));
  };
  const auto path_from_here = [&] {
    const int level = int(plan.size()) - 1;
    const double end = plan.back().pressure, p0 = end / scene.path.ocr;
    if (scene.path.ocr > 1)
      for (double q : falling(p0, end, prog.steps_per_decade, prog.decompression_steps_per_decade))
        plan.push_back(relax(q, Branch::decompression));
    append_path_stages(scene, p0, plan);
    resume_from = level;
  };
  const bool has_path = scene.path.type != PathSpec::Type::none;
  const std::vector<double>& at = scene.path.at;
  size_t next_at = 0;
  // Each consolidation pressure of path.at: the first compression state at or above it.
  const auto path_if_at = [&](double p) {
    if (!has_path || next_at >= at.size() || p < at[next_at] * (1.0 - 1e-9)) return;
    while (next_at < at.size() && p >= at[next_at] * (1.0 - 1e-9)) ++next_at;
    path_from_here();
  };

  push(relax(prog.pressure, Branch::compression));
  path_if_at(prog.pressure);
  const std::vector<double> up = rising(prog.pressure, prog.max_pressure, prog.steps_per_decade);
  size_t next_cycle = 0;
  for (double p : up) {
    push(relax(p, Branch::compression));
    if (next_cycle < prog.cycles.size() && p >= prog.cycles[next_cycle] * (1.0 - 1e-9)) {
      ++next_cycle;
      for (double q : falling(prog.pressure, p, prog.steps_per_decade, prog.decompression_steps_per_decade))
        plan.push_back(relax(q, Branch::unload));
      for (double q : rising(prog.pressure, p, prog.steps_per_decade)) plan.push_back(relax(q, Branch::reload));
    }
    path_if_at(p);
  }
  // A level between the last step and the nominal top (a grid that stops short of it): the top,
  // unless a path from the top is planned already (resume_from is still set: nothing followed it).
  if (has_path && next_at < at.size()) {
    next_at = at.size();
    if (resume_from < 0) path_from_here();
  }
  if (prog.decompress && !up.empty()) {
    for (double q : falling(prog.pressure, up.back(), prog.steps_per_decade, prog.decompression_steps_per_decade))
      push(relax(q, Branch::decompression));
  }
  if (has_path && at.empty()) path_from_here();
  return plan;
}

int first_program_stage(const std::vector<Stage>& plan) {
  for (int k = 0; k < int(plan.size()); ++k)
    if (plan[k].branch == Branch::compression) return k;
  return int(plan.size());
}

}  // namespace cohdem
