#pragma once
// A scene: material, grains, sample, loading program, numerics, equilibrium tolerances and
// outputs, read from a TOML file. Values are in any consistent unit system; the defaults are
// the model's, in units of the largest diameter a, the mass m of a disk of diameter a, and F0.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/scene/path_spec.hpp"
#include "kernels/contact_params.hpp"

namespace cohdem {

// A scene that cannot be used; the message names the key and the allowed range.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MaterialSpec {
  double k_n = 1e5;    // [material] K_N > 0
  double k_t = -1;     // [material] K_T > 0, default K_N (negative here = not given)
  double k_r = -1;     // [material] K_R >= 0, default 1e-4 K_N a^2
  double mu = 0.5;     // [material] mu >= 0
  double mu_r = 0.0;   // [material] mu_R >= 0 (0: no rolling resistance)
  double e_n = 0.015;  // [material] e_N in (0, 1]
  // [material] rolling_damping in [0, 1]: damping ratio of an optional rolling dashpot, not in
  // the model's law (0, the default); it vanishes at rest, so it changes no equilibrium state.
  double rolling_damping = 0.0;
  double tangential_damping = 0.0;  // [material] tangential_damping in [0, 1]: the same for sliding
  double f0 = 1.0;                  // [material] F0 >= 0 (0: cohesionless)
  double d0 = 1e-3;                 // [material] D0 > 0 when F0 > 0
};

struct GrainsSpec {
  double d_max = 1.0;     // [grains] d_max = a > 0
  double d_min = 0.5;     // [grains] d_min in (0, d_max]
  double mass_max = 1.0;  // [grains] mass_max = m, mass of a disk of diameter a, > 0
};

// Preparations of MODEL.md section 6.
enum class SampleType { type1, type2, cohesionless };
const char* sample_type_name(SampleType t);  // "type1", "type2", "cohesionless"

struct SampleSpec {
  // [sample] type: "type1" | "type2" | "cohesionless", or an array of them (a campaign).
  std::vector<SampleType> types = {SampleType::type1};
  int n = 1400;                   // [sample] N >= 2
  double phi = 0.36;              // [sample] phi: solid fraction Phi_I of the fluid, in (0, 0.5]
  std::uint64_t seed = 1;         // [sample] seed: of the first sample
  int samples = 1;                // [sample] samples >= 1: seeds seed, seed + 1, ...
  int mc_sweeps = 200;            // [sample] mc_sweeps >= 0: hard-disk Monte Carlo sweeps of the fluid
  double v0 = 9.5;                // [sample] V0_over_Vstar > 0: type 2 agitation, V0 / V*
  bool agitate_rotation = false;  // [sample] agitation = "translation" | "translation_rotation" (type 2)
  double gas_v0 = 0.0;            // [sample] gas_V0_over_VP >= 0: cohesionless gas, V0 / (a sqrt(P / m))
  double aggregation_time = 5e3;  // [sample] aggregation_time > 0: type 2 budget, units of T0
  std::string from;               // [sample] from: a LAMMPS data file as the fluid, relative to the scene file
};

// Exactly one of [program] P_star (= a P / F0, needs F0 > 0), P_over_KN or P (absolute) for the
// pressure of the prepared sample, and the same unit for the rest (P_star_max, cycles, ...).
struct ProgramSpec {
  std::string type = "compress";           // [program] type: "compress" (stepwise, MODEL.md section 6)
  double pressure = 0.0;                   // resolved absolute pressure P >= 0 of the prepared sample
  double max_pressure = -1.0;              // [program] P_star_max (...): top of the compression, >= P; default P
  int steps_per_decade = 8;                // [program] steps_per_decade >= 1: pressure factor 10^(1/n) per step
  bool decompress = false;                 // [program] decompress: back down to P after the top
  int decompression_steps_per_decade = 8;  // [program] decompression_steps_per_decade >= 1
  std::vector<double> cycles;              // [program] cycles: unload at these pressures, reload past them
  double max_time = 2e4;                   // [program] max_time > 0: time budget per state, units of T0
  bool stop_on_failure = true;             // [program] on_failure = "stop" | "continue"
  bool moduli = false;                     // [program] moduli: elastic moduli of every equilibrium state
  bool moduli_geometric = false;           // [program] moduli_geometric: with the geometric terms
};

struct NumericsSpec {
  double dt_fraction = 0.05;     // [numerics] dt_fraction: dt / sqrt(m_min / K_N), in (0, stability]
  double skin = 0.1;             // [numerics] skin: Verlet skin in units of a, > 0
  double inertia_number = 0.05;  // [numerics] I_a = eps_dot_max T0, > 0
  // [numerics] cell_mass: in units of cell_mass_unit, > 0. The default is inside the massless
  // limit of the stress control, where the states no longer depend on it (docs/ACCURACY.md).
  double cell_mass = 0.01;
  // [numerics] cell_mass_unit = "F1_T0" ((F1 / a) T0^2: the cell's response to a stress error
  // independent of N and P) | "sample" (the total mass of the grains: an inertia that grows with
  // the sample, as the mass of grains pushed by walls does; docs/NUMERICS.md "Stress control").
  bool cell_mass_per_sample = false;
  double cell_damping = 0.0;  // [numerics] cell_damping: >= 0, in units of 1/T0
  int check_every = 100;      // [numerics] check_every: steps between equilibrium checks >= 1
  // [numerics] local_damping in [0, 1): local (non-viscous) damping of the relaxations towards
  // equilibrium, never of the type-2 aggregation; 0: Newton's equations unchanged throughout.
  double local_damping = 0.3;
  // [numerics] local_damping_settle_time >= 0, units of T0: local damping acts only once no
  // contact has been made or lost for this long (host/dynamics/damping_gate.hpp); 0: from the start.
  // The defaults reach the states of Newton's equations (docs/ACCURACY.md).
  double local_damping_settle_time = 5.0;
};

struct EquilibriumSpec {  // tolerance factors of MODEL.md section 5, all > 0
  double force = 1e-5;    // [equilibrium] force: in units of F1
  double moment = 1e-5;   // [equilibrium] moment: in units of F1 a
  double stress = 1e-5;   // [equilibrium] stress: in units of F1 / a
  double kinetic = 5e-8;  // [equilibrium] kinetic: per grain, in units of F1 a
};

struct OutputSpec {
  // [output] directory: one run file per sample (TYPE_sSEED.h5) and the campaign summary.
  std::string directory = "cohdem_out";
  int timeseries_every = 1000;    // [output] timeseries_every: steps between rows >= 1
  double progress_seconds = 5.0;  // [output] progress_seconds: between progress lines, >= 0
  bool render = false;            // [output] render: a force-network PNG of every saved state
  int render_width = 1600;        // [output] render_width: its width in pixels, 16..16384
};

// [analysis]: the measurements of MODEL.md section 7 (cohdem analyze, cohdem plot).
struct AnalysisSpec {
  bool at_end = false;      // [analysis] at_end: analyze and plot each sample when it completes
  double mesh_per_a = 8;    // [analysis] mesh_per_a > 0: indicator mesh cells per diameter a
  int supersampling = 4;    // [analysis] supersampling >= 1: s x s points per mesh cell
  int histogram_bins = 40;  // [analysis] histogram_bins >= 1: force distributions
};

struct Scene {
  std::string text;    // the TOML source, stored with every output
  std::string source;  // file name, for messages
  MaterialSpec material;
  GrainsSpec grains;
  SampleSpec sample;
  ProgramSpec program;
  PathSpec path;  // after the program; type none without [path]
  NumericsSpec numerics;
  EquilibriumSpec equilibrium;
  OutputSpec output;
  AnalysisSpec analysis;

  // Derived quantities.
  ContactParams contact_params() const;
  double m_min() const;            // mass of the smallest disk, m (d_min / a)^2
  double neighbor_cutoff() const;  // d_max + D0 (with adhesion) + skin d_max
  // The fewest disks whose periodic cell stays twice the neighbor cutoff wide even at the densest
  // packing (the neighbor list's nearest-image convention needs it); a double, since it may
  // exceed any int for extreme grains.
  double fewest_disks() const;
  double time_step() const;            // dt_fraction sqrt(m_min / K_N)
  double inertial_time() const;        // T0 = sqrt(a m / F0), or sqrt(m / P) without adhesion
  double force_scale() const;          // F1 = max(F0, P a) at the program's pressure
  double force_scale(double p) const;  // F1 at pressure P
  // |F_N| at or below this counts as zero (z0, rattlers, elastic network): the force tolerance
  // of the equilibrium criterion, 1e-5 F1 by default.
  double zero_force(double p) const;
  double reduced_pressure(double p) const;  // P* = a P / F0, or P / K_N without adhesion
  const char* pressure_name() const;        // "P*" or "P/K_N"
  double inertial_time_at(double p) const;  // T0 at pressure P (differs from T0 only if F0 = 0)
};

// Parses and validates a scene. Throws SceneError naming the key and the allowed range.
Scene parse_scene(const std::string& toml_text, const std::string& source_name);
Scene load_scene(const std::string& path);

// Largest stable dt_fraction for this material and grains (docs/SCENES.md, "Time step and
// stability").
double stable_dt_fraction(const MaterialSpec& material, const GrainsSpec& grains);

}  // namespace cohdem
