#include "state_observers.hpp"

#include <exception>
#include <string>

#include "host/analysis/run_analysis.hpp"
#include "host/elastic/state_moduli.hpp"
#include "host/pictures/state_picture.hpp"
#include "plot_runs.hpp"

namespace cohdem {
namespace {

// [program] moduli: the moduli of every relaxed state that met all its criteria, stored with it.
class ModuliObserver : public StateObserver {
 public:
  std::string name() const override { return "moduli"; }
  void before_save(const SavedState& s, StateAttachments& attached) override {
    if (s.stage.kind != Stage::Kind::relax || !s.record.criteria.all()) return;
    ModuliOptions options;
    options.geometric = s.scene.program.moduli_geometric;
    attached.moduli = state_moduli(s.scene, s.record.state, options);
  }
};

// [output] render: the force network of every saved state, RUN_00012.png beside the run file
// (but those of a sheared cell).
class PictureObserver : public StateObserver {
 public:
  std::string name() const override { return "pictures"; }
  void after_save(const SavedState& s) override {
    if (is_sheared(s.record.state.cell)) return;  // not drawn yet (system_state.hpp): no picture, no stop
    PictureRequest picture;
    picture.style.width_px = s.scene.output.render_width;
    write_state_picture(s.run_file, s.scene, s.index, s.record, picture, numbered_picture(s.run_file, s.index));
  }
};

// [analysis] at_end: the analysis stored in the run file, the plots in RUN_plots/.
class AnalysisObserver : public StateObserver {
 public:
  std::string name() const override { return "analysis"; }
  std::string sample_complete(const Scene&, const std::string& run_file) override {
    analyze_run(run_file, true);
    const std::string plots = run_file.substr(0, run_file.size() - 3) + "_plots";
    try {
      return app::plot_runs({run_file}, plots) == 0 ? "" : "the plots failed (plot_run.py): see above";
    } catch (const std::exception& e) {  // no script: the states and the analysis are saved all the same
      return std::string("the plots failed: ") + e.what();
    }
  }
};

}  // namespace

StateObservers scene_observers(const Scene& scene) {
  StateObservers out;
  if (scene.program.moduli) out.push_back(std::make_shared<ModuliObserver>());
  if (scene.output.render) out.push_back(std::make_shared<PictureObserver>());
  if (scene.analysis.at_end) out.push_back(std::make_shared<AnalysisObserver>());
  return out;
}

}  // namespace cohdem
