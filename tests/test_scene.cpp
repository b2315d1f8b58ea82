// Scene parsing: the shipped scenes, the defaults, the derived quantities, and one case per
// rejected input, each checking that the message names the key and the allowed range.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "host/scene/scene.hpp"

namespace cohdem {
namespace {

const std::string kProgram = "[program]\nP_star = 0.01\n";  // the one required table

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The SceneError message for text, or "" (and a failure) when it parses.
std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "bad.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

TEST(Scene, ShippedDefaultScene) {
  const std::string path = std::string(COHDEM_SOURCE_DIR) + "/scenes/default.toml";
  const Scene s = load_scene(path);
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(s.text, read_text(path));
  EXPECT_EQ(s.sample.n, 1400);
  EXPECT_EQ(s.sample.phi, 0.36);
  EXPECT_EQ(s.sample.seed, 1u);
  EXPECT_EQ(s.material.mu_r, 0.005);
  EXPECT_EQ(s.material.k_t, 1e5);              // default K_N
  EXPECT_DOUBLE_EQ(s.material.k_r, 10.0);      // default 1e-4 K_N a^2
  EXPECT_DOUBLE_EQ(s.program.pressure, 0.01);  // P = P* F0 / a
  EXPECT_TRUE(s.program.stop_on_failure);
  EXPECT_EQ(s.output.directory, "out/default");
  ASSERT_EQ(s.sample.types.size(), 1u);
  EXPECT_EQ(s.sample.types[0], SampleType::type2);
  EXPECT_DOUBLE_EQ(s.sample.v0, 9.5);
  EXPECT_DOUBLE_EQ(s.program.max_pressure, 13.33);
  EXPECT_TRUE(s.program.decompress);
  EXPECT_DOUBLE_EQ(s.inertial_time(), 1.0);
  EXPECT_DOUBLE_EQ(s.force_scale(), 1.0);
  // The published protocol's cell: 1/12 of the grains' mass (docs/VALIDATION.md).
  EXPECT_TRUE(s.numerics.cell_mass_per_sample);
  EXPECT_NEAR(s.numerics.cell_mass, 1.0 / 12.0, 1e-15);
}

TEST(Scene, ShippedCohesionlessScene) {
  const Scene s = load_scene(std::string(COHDEM_SOURCE_DIR) + "/scenes/cohesionless_small.toml");
  EXPECT_EQ(s.material.f0, 0.0);
  EXPECT_EQ(s.sample.n, 200);
  EXPECT_DOUBLE_EQ(s.program.pressure, 10.0);  // 1e-4 K_N
  EXPECT_DOUBLE_EQ(s.inertial_time(), std::sqrt(1.0 / 10.0));
  EXPECT_DOUBLE_EQ(s.force_scale(), 10.0);  // P a > F0 = 0
  EXPECT_EQ(s.output.directory, "out/cohesionless_small");
  ASSERT_EQ(s.sample.types.size(), 1u);
  EXPECT_EQ(s.sample.types[0], SampleType::cohesionless);  // the only preparation without adhesion
}

TEST(Scene, DefaultsApplied) {
  const Scene s = parse_scene(kProgram, "min.toml");
  const Scene d;  // the header's defaults
  EXPECT_EQ(s.source, "min.toml");
  EXPECT_EQ(s.text, kProgram);
  EXPECT_EQ(s.material.k_n, 1e5);
  EXPECT_EQ(s.material.k_t, 1e5);
  EXPECT_DOUBLE_EQ(s.material.k_r, 10.0);
  EXPECT_EQ(s.material.mu, d.material.mu);
  EXPECT_EQ(s.material.e_n, d.material.e_n);
  EXPECT_EQ(s.grains.d_min, d.grains.d_min);
  EXPECT_EQ(s.sample.n, d.sample.n);
  EXPECT_EQ(s.numerics.dt_fraction, d.numerics.dt_fraction);
  EXPECT_EQ(s.numerics.check_every, d.numerics.check_every);
  EXPECT_EQ(s.equilibrium.kinetic, d.equilibrium.kinetic);
  EXPECT_EQ(s.output.directory, d.output.directory);
  EXPECT_EQ(s.program.max_pressure, s.program.pressure);  // a single state unless a top is given
  EXPECT_EQ(s.sample.samples, 1);
  EXPECT_EQ(s.program.max_time, d.program.max_time);
}

TEST(Scene, StiffnessDefaultsFollowKNAndDmax) {
  const Scene s = parse_scene("[material]\nK_N = 2e5\n[grains]\nd_max = 2\nd_min = 1\n" + kProgram, "t.toml");
  EXPECT_EQ(s.material.k_t, 2e5);
  EXPECT_DOUBLE_EQ(s.material.k_r, 1e-4 * 2e5 * 4.0);
  const Scene given = parse_scene("[material]\nK_T = 3e4\nK_R = 0\n" + kProgram, "t.toml");
  EXPECT_EQ(given.material.k_t, 3e4);
  EXPECT_EQ(given.material.k_r, 0.0);
}

TEST(Scene, IntegersAcceptedForFloats) {
  const Scene s = parse_scene("[material]\nK_N = 100000\nmu = 1\n" + kProgram, "t.toml");
  EXPECT_EQ(s.material.k_n, 1e5);
  EXPECT_EQ(s.material.mu, 1.0);
}

TEST(Scene, DerivedQuantities) {
  const Scene s = parse_scene(kProgram, "t.toml");
  const ContactParams p = s.contact_params();
  EXPECT_NEAR(p.zeta, 0.8008, 1e-4);
  EXPECT_EQ(p.k_n, 1e5);
  EXPECT_EQ(p.k_t, 1e5);
  EXPECT_DOUBLE_EQ(p.k_r, 10.0);
  EXPECT_EQ(p.mu, 0.5);
  EXPECT_EQ(p.f0, 1.0);
  EXPECT_EQ(p.d0, 1e-3);
  EXPECT_DOUBLE_EQ(s.m_min(), 0.25);
  EXPECT_DOUBLE_EQ(s.time_step(), 0.05 * std::sqrt(0.25 / 1e5));
  EXPECT_DOUBLE_EQ(s.inertial_time(), 1.0);
  const Scene elastic = parse_scene("[material]\ne_N = 1\n" + kProgram, "t.toml");
  EXPECT_EQ(elastic.contact_params().zeta, 0.0);
}

TEST(Scene, DimensionalUnits) {
  // a = 2, m = 3, F0 = 4: T0 = sqrt(a m / F0), P = P* F0 / a, F1 = max(F0, P a).
  const Scene s = parse_scene(
      "[material]\nF0 = 4\n[grains]\nd_max = 2\nd_min = 1\nmass_max = 3\n"
      "[program]\nP_star = 13.33\n",
      "t.toml");
  EXPECT_DOUBLE_EQ(s.program.pressure, 13.33 * 4 / 2);
  EXPECT_DOUBLE_EQ(s.inertial_time(), std::sqrt(2.0 * 3.0 / 4.0));
  EXPECT_DOUBLE_EQ(s.force_scale(), 13.33 * 4);
  EXPECT_DOUBLE_EQ(s.m_min(), 0.75);
  const Scene abs = parse_scene("[program]\nP = 2.5\n", "t.toml");
  EXPECT_DOUBLE_EQ(abs.program.pressure, 2.5);
  const Scene kn = parse_scene("[material]\nK_N = 1e6\n[program]\nP_over_KN = 1e-5\n", "t.toml");
  EXPECT_DOUBLE_EQ(kn.program.pressure, 10.0);
}

TEST(Scene, StableDtFraction) {
  MaterialSpec m;
  GrainsSpec g;
  // zeta(e_N = 0.015): the damped normal mode is the limit here
  const double ln_e = std::log(0.015);
  const double pi = 3.14159265358979323846;
  const double zeta = -ln_e / std::sqrt(pi * pi + ln_e * ln_e);
  EXPECT_NEAR(parse_scene(kProgram, "t.toml").contact_params().zeta, zeta, 1e-14);
  // The normal dashpot reads the predicted end-of-step velocity: zeta counts twice.
  const double normal = 2 * (std::sqrt(1 + 4 * zeta * zeta) - 2 * zeta) / std::sqrt(2.0) / std::sqrt(3.0);
  EXPECT_DOUBLE_EQ(stable_dt_fraction(m, g), normal);
  m.e_n = 1;  // undamped: the tangential-rotational mode (1/m_eff = 6/m) is then the limit
  EXPECT_DOUBLE_EQ(stable_dt_fraction(m, g), 2 / std::sqrt(6.0) / std::sqrt(3.0));
  m.tangential_damping = 1;  // its dashpot acts on the mode of mass m/6 with ratio sqrt(3) zeta_t
  EXPECT_DOUBLE_EQ(stable_dt_fraction(m, g), 2 * (2 - std::sqrt(3.0)) / std::sqrt(6.0) / std::sqrt(3.0));
  m.tangential_damping = 0;
  m.mu_r = 0.1;  // stiff rolling: omega_r = sqrt(2 K_R / I), I = m_min d_min^2 / 8
  m.k_r = 1e2 * m.k_n;
  const double i_min = 0.25 * 0.25 / 8;
  EXPECT_DOUBLE_EQ(stable_dt_fraction(m, g),
                   2 / std::sqrt(2 * m.k_r / i_min) / std::sqrt(3.0) / std::sqrt(0.25 / m.k_n));
  m.rolling_damping = 0.5;  // fed the half-step spin, like the tangential one
  EXPECT_DOUBLE_EQ(stable_dt_fraction(m, g), 2 * (std::sqrt(1.25) - 0.5) / std::sqrt(2 * m.k_r / i_min) /
                                                 std::sqrt(3.0) / std::sqrt(0.25 / m.k_n));
}

// The neighbor list needs a cell twice its cutoff wide, even at the densest packing: with the
// default grains (mean disk area pi/4 7/12), D0 = 1e-3 and skin 0.1 that takes N >= 10.
TEST(Scene, FewestDisksFollowTheNeighborCutoff) {
  EXPECT_EQ(parse_scene("[sample]\nN = 10\n" + kProgram, "t.toml").sample.n, 10);
  const std::string nine = error_of("[sample]\nN = 9\n" + kProgram);
  for (const char* part :
       {"sample.N = 9 is out of range", "[10, 100000000]", "d_max + D0 + skin = 1.101", "densest packing"})
    EXPECT_NE(nine.find(part), std::string::npos) << "missing '" << part << "' in: " << nine;
  // A wider skin and range need more disks; without adhesion D0 does not count.
  EXPECT_NE(
      error_of("[material]\nD0 = 0.5\n[numerics]\nskin = 0.5\n[sample]\nN = 20\n" + kProgram).find("[32, 100000000]"),
      std::string::npos);
  EXPECT_EQ(
      parse_scene("[material]\nF0 = 0\nD0 = 5\n[sample]\nN = 10\n[program]\nP_over_KN = 1e-4\n", "t.toml").sample.n,
      10);
}

TEST(Scene, FolderIsNoScene) {
  try {
    load_scene("/tmp");
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("'/tmp' is a folder"), std::string::npos) << e.what();
  }
}

TEST(Scene, EndlessInputIsNoScene) {
  try {
    load_scene("/dev/zero");
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("'/dev/zero' is larger than 16 MiB"), std::string::npos) << e.what();
  }
}

// Extreme but legal scenes: any consistent unit system, the stiffest and softest materials the
// extremes study runs (scripts/extremes.sh), and the bounds' own values.
TEST(Scene, LegalExtremesParse) {
  const Scene si = parse_scene(
      "[material]\nK_N = 1e3\nF0 = 1e-5\nD0 = 1e-7\n[grains]\nd_max = 1e-4\nd_min = 5e-5\nmass_max = 1e-9\n"
      "[program]\nP = 1e-2\n",
      "t.toml");
  EXPECT_DOUBLE_EQ(si.inertial_time(), std::sqrt(1e-4 * 1e-9 / 1e-5));
  EXPECT_NO_THROW(parse_scene("[material]\nK_N = 1e7\n[program]\nP_star = 0.1\nmax_time = 5\n", "t.toml"));
  EXPECT_NO_THROW(parse_scene("[material]\nK_N = 1e3\n[numerics]\ndt_fraction = 0.2\n" + kProgram, "t.toml"));
  EXPECT_NO_THROW(parse_scene("[material]\nF0 = 1.5e6\n" + kProgram, "t.toml"));
  EXPECT_NO_THROW(parse_scene("[material]\nF0 = 0\n[program]\nP_over_KN = 1e-4\nP_over_KN_max = 15\n", "t.toml"));
  EXPECT_NO_THROW(parse_scene("[output]\nrender_width = 64\n[analysis]\nmesh_per_a = 1024\n" + kProgram, "t.toml"));
  EXPECT_NO_THROW(parse_scene("[sample]\ntype = [\"type1\", \"type2\"]\nsamples = 3\n" + kProgram, "t.toml"));
}

TEST(Scene, MissingFile) {
  try {
    load_scene("/nonexistent/scene.toml");
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read scene file '/nonexistent/scene.toml'"), std::string::npos)
        << e.what();
  }
}

// One rejected input: its TOML and the substrings its message must contain.
struct BadInput {
  const char* name;
  std::string toml;
  std::vector<std::string> expect;
};

std::ostream& operator<<(std::ostream& os, const BadInput& b) { return os << b.name; }

class SceneRejects : public ::testing::TestWithParam<BadInput> {};

TEST_P(SceneRejects, NamesKeyAndRange) {
  const std::string message = error_of(GetParam().toml);
  EXPECT_EQ(message.rfind("scene bad.toml: ", 0), 0u) << message;
  for (const std::string& part : GetParam().expect)
    EXPECT_NE(message.find(part), std::string::npos) << "missing '" << part << "' in: " << message;
}

const std::string P = kProgram;
INSTANTIATE_TEST_SUITE_P(
    Scene, SceneRejects,
    ::testing::Values(
        BadInput{"SyntaxError", "[material]\nK_N = = 3\n" + P, {"syntax error", "line 2"}},
        // Values whose plan or scales would not be finite (once a hang or a memory blow-up).
        BadInput{"PressureOverflows",
                 "[material]\nF0 = 0\n[sample]\ntype = \"cohesionless\"\n[program]\nP_over_KN = 1e308\n",
                 {"program.P_over_KN = 1e+308 is out of range", "[0, 1e+295]"}},
        BadInput{"StepsPerDecadeHuge",
                 "[program]\nP_star = 0.01\nsteps_per_decade = 1000000000\n",
                 {"program.steps_per_decade = 1000000000", "[1, 10000]"}},
        BadInput{"ProgramOfTooManyStates",
                 "[program]\nP_star = 1e-10\nP_star_max = 1e10\nsteps_per_decade = 10000\n",
                 {"program.steps_per_decade = 10000", "makes 2e+05 states", "at most 100000"}},
        BadInput{"UnknownKey", "[material]\nfoo = 1\n" + P, {"unknown key 'material.foo'", "K_N"}},
        BadInput{"UnknownSubTable", "[material.foo]\n" + P, {"unknown key 'material.foo'"}},
        BadInput{"UnknownTable", "[materials]\nK_N = 1\n" + P, {"unknown table 'materials'"}},
        BadInput{"UnknownRootKey", "N = 3\n" + P, {"unknown key 'N'"}},
        BadInput{"TableNotTable", "material = 3\n" + P, {"'material' must be a table"}},
        BadInput{"StringForNumber", "[material]\nK_N = \"big\"\n" + P, {"material.K_N must be a number", "string"}},
        BadInput{"BoolForNumber", "[material]\nmu = true\n" + P, {"material.mu must be a number"}},
        BadInput{"FloatForInteger", "[sample]\nN = 1400.0\n" + P, {"sample.N must be an integer", "floating-point"}},
        BadInput{"NotFinite", "[material]\nmu = inf\n" + P, {"material.mu = inf", "finite"}},
        BadInput{"NegativeKN", "[material]\nK_N = -1\n" + P, {"material.K_N = -1 is out of range", "[1e-100, 1e+100]"}},
        BadInput{"ZeroKT", "[material]\nK_T = 0\n" + P, {"material.K_T = 0", "[1e-100, 1e+100]"}},
        BadInput{"NegativeKR", "[material]\nK_R = -1\n" + P, {"material.K_R = -1", "0 or [1e-100, 1e+100]"}},
        BadInput{"NegativeMu", "[material]\nmu = -0.1\n" + P, {"material.mu = -0.1", "[0, inf)"}},
        BadInput{"NegativeMuR", "[material]\nmu_R = -1\n" + P, {"material.mu_R = -1", "0 or [1e-100, 1e+100]"}},
        BadInput{"ENZero", "[material]\ne_N = 0\n" + P, {"material.e_N = 0", "(0, 1]"}},
        BadInput{"ENAboveOne", "[material]\ne_N = 1.5\n" + P, {"material.e_N = 1.5 is out of range: allowed (0, 1]"}},
        BadInput{"TangentialDampingAboveOne",
                 "[material]\ntangential_damping = 2\n" + P,
                 {"material.tangential_damping = 2", "[0, 1]"}},
        BadInput{"NegativeRollingDamping",
                 "[material]\nrolling_damping = -0.1\n" + P,
                 {"material.rolling_damping = -0.1", "[0, 1]"}},
        BadInput{"NegativeF0", "[material]\nF0 = -1\n" + P, {"material.F0 = -1", "0 or [1e-100, 1e+100]"}},
        BadInput{"ZeroD0WithAdhesion", "[material]\nD0 = 0\n" + P, {"material.D0 = 0", "[1e-100, 1e+100] when F0 > 0"}},
        BadInput{"ZeroDmax", "[grains]\nd_max = 0\n" + P, {"grains.d_max = 0", "[1e-100, 1e+100]"}},
        BadInput{"DminAboveDmax",
                 "[grains]\nd_min = 1.5\n" + P,
                 {"grains.d_min = 1.5", "[1e-100 grains.d_max, grains.d_max = 1]"}},
        BadInput{"ZeroDmin", "[grains]\nd_min = 0\n" + P, {"grains.d_min = 0", "[1e-100 grains.d_max"}},
        BadInput{"ZeroMass", "[grains]\nmass_max = 0\n" + P, {"grains.mass_max = 0", "[1e-100, 1e+100]"}},
        BadInput{"NTooSmall", "[sample]\nN = 1\n" + P, {"sample.N = 1", "[2, 100000000]"}},
        BadInput{"NTooFewForTheCell",
                 "[sample]\nN = 3\n" + P,
                 {"sample.N = 3 is out of range", "[10, 100000000]", "neighbor cutoff"}},
        BadInput{"NTooLarge", "[sample]\nN = 200000000\n" + P, {"sample.N = 200000000", "[2,"}},
        BadInput{"SampleType",
                 "[sample]\ntype = \"grid\"\n" + P,
                 {"sample.type = \"grid\"", "\"type1\" | \"type2\" | \"cohesionless\""}},
        BadInput{"SampleTypeNotAString", "[sample]\ntype = 3\n" + P, {"sample.type", "a string or an array"}},
        BadInput{"CohesionlessTypeWithAdhesion",
                 "[sample]\ntype = \"cohesionless\"\n" + P,
                 {"sample.type = \"cohesionless\" needs material.F0 = 0"}},
        BadInput{"Type2WithoutAdhesion",
                 "[material]\nF0 = 0\n[sample]\ntype = \"type2\"\n[program]\nP_over_KN = 1e-4\n",
                 {"sample.type = \"type2\" needs adhesion"}},
        BadInput{"ZeroSamples", "[sample]\nsamples = 0\n" + P, {"sample.samples = 0", "[1,"}},
        BadInput{"NegativeSweeps", "[sample]\nmc_sweeps = -1\n" + P, {"sample.mc_sweeps = -1", "[0,"}},
        BadInput{"ZeroV0", "[sample]\nV0_over_Vstar = 0\n" + P, {"sample.V0_over_Vstar = 0", "(0, inf)"}},
        BadInput{"Agitation",
                 "[sample]\nagitation = \"spin\"\n" + P,
                 {"sample.agitation = \"spin\"", "\"translation\" | \"translation_rotation\""}},
        BadInput{"NegativeGasAgitation",
                 "[sample]\nV0_over_Vstar = 1\ngas_V0_over_VP = -1\n" + P,
                 {"sample.gas_V0_over_VP = -1", "[0, inf)"}},
        // sqrt(P / K_N) = 0.01: collisions at 11 V_P overlap by 0.11 a, above 0.1 a.
        BadInput{"GasTooFast",
                 "[material]\nF0 = 0\n[sample]\ntype = \"cohesionless\"\ngas_V0_over_VP = 11\n[program]\n"
                 "P_over_KN = 1e-4\n",
                 {"sample.gas_V0_over_VP = 11", "[0, 10]", "overlap by 0.11 a"}},
        BadInput{"TopBelowStart",
                 "[program]\nP_star = 0.1\nP_star_max = 0.01\n",
                 {"program.P_star_max = 0.01", "[program.P_star = 0.1, 1e+300]"}},
        BadInput{"TopInAnotherUnit",
                 "[program]\nP_star = 0.1\nP_max = 1\n",
                 {"program.P_max does not match the unit of program.P_star"}},
        BadInput{"CycleOutsideTheProgram",
                 "[program]\nP_star = 0.01\nP_star_max = 1\ncycles = [2]\n",
                 {"program.cycles = 2", "(0.01, 1)"}},
        BadInput{"CyclesNotNumbers",
                 "[program]\nP_star = 0.01\nP_star_max = 1\ncycles = [\"a\"]\n",
                 {"program.cycles", "array of finite numbers"}},
        BadInput{"ZeroStepsPerDecade",
                 "[program]\nP_star = 0.01\nsteps_per_decade = 0\n",
                 {"program.steps_per_decade = 0", "[1,"}},
        BadInput{
            "DecompressNotABoolean", "[program]\nP_star = 0.01\ndecompress = 1\n", {"program.decompress", "a boolean"}},
        BadInput{"LocalDampingOne", "[numerics]\nlocal_damping = 1\n" + P, {"numerics.local_damping = 1", "[0, 1)"}},
        BadInput{"StepwiseFromZero",
                 "[program]\nP_star = 0\nP_star_max = 1\n",
                 {"program.P_star = 0 cannot start a stepwise compression"}},
        BadInput{"PhiTooLarge",
                 "[sample]\nphi = 0.6\n" + P,
                 {"sample.phi = 0.6", "(0, 0.5]", "random sequential insertion"}},
        BadInput{"PhiAboveHexagonal", "[sample]\nphi = 0.95\n" + P, {"sample.phi = 0.95", "(0, 0.5]", "0.9069"}},
        BadInput{"PhiZero", "[sample]\nphi = 0\n" + P, {"sample.phi = 0", "(0, 0.5]"}},
        BadInput{"NegativeSeed", "[sample]\nseed = -1\n" + P, {"sample.seed = -1", "[0,"}},
        BadInput{"NoProgram", "", {"no pressure given", "program.P_star", "program.P_over_KN"}},
        BadInput{"NoPressure", "[program]\nmax_time = 10\n", {"no pressure given", "program.P "}},
        BadInput{"TwoPressures",
                 "[program]\nP_star = 0.01\nP = 3\n",
                 {"program.P_star and program.P are given", "exactly one"}},
        BadInput{
            "PStarWithoutAdhesion", "[material]\nF0 = 0\n" + P, {"program.P_star", "material.F0 > 0", "P_over_KN"}},
        BadInput{"NegativePressure", "[program]\nP_over_KN = -1e-5\n", {"program.P_over_KN = -1e-05", "[0, 1e+295]"}},
        BadInput{"CohesionlessZeroPressure", "[material]\nF0 = 0\n[program]\nP = 0\n", {"cohesionless", "P > 0"}},
        BadInput{"ZeroMaxTime", P + "max_time = 0\n", {"program.max_time = 0", "(0, inf)"}},
        BadInput{
            "OnFailure", P + "on_failure = \"retry\"\n", {"program.on_failure = \"retry\"", "\"stop\" | \"continue\""}},
        BadInput{"ProgramType", P + "type = \"shear\"\n", {"program.type", "\"compress\""}},
        BadInput{"DtBeyondStability",
                 "[numerics]\ndt_fraction = 0.5\n" + P,
                 {"numerics.dt_fraction = 0.5", "(0, 0.2339]", "stability estimate"}},
        BadInput{"DtBeyondDampedNormalMode",
                 "[numerics]\ndt_fraction = 0.3\n" + P,
                 {"numerics.dt_fraction = 0.3", "(0, 0.2339]", "stability estimate"}},
        BadInput{"DtZero", "[numerics]\ndt_fraction = 0\n" + P, {"numerics.dt_fraction = 0"}},
        BadInput{"DefaultDtUnstable",
                 "[material]\nmu_R = 0.1\nK_R = 1e7\n" + P,
                 {"numerics.dt_fraction = 0.05", "default value", "stability estimate"}},
        BadInput{"ZeroSkin", "[numerics]\nskin = 0\n" + P, {"numerics.skin = 0", "(0, inf)"}},
        BadInput{
            "ZeroInertiaNumber", "[numerics]\ninertia_number = 0\n" + P, {"numerics.inertia_number = 0", "(0, inf)"}},
        BadInput{"ZeroCellMass", "[numerics]\ncell_mass = 0\n" + P, {"numerics.cell_mass = 0", "(0, inf)"}},
        BadInput{"CellMassUnit",
                 "[numerics]\ncell_mass_unit = \"kg\"\n" + P,
                 {"numerics.cell_mass_unit = \"kg\"", "\"F1_T0\" | \"sample\""}},
        BadInput{
            "NegativeCellDamping", "[numerics]\ncell_damping = -1\n" + P, {"numerics.cell_damping = -1", "[0, inf)"}},
        BadInput{
            "ZeroCheckEvery", "[numerics]\ncheck_every = 0\n" + P, {"numerics.check_every = 0", "[1, 2147483647]"}},
        BadInput{"ZeroForceTolerance", "[equilibrium]\nforce = 0\n" + P, {"equilibrium.force = 0", "(0, inf)"}},
        BadInput{"ZeroMomentTolerance", "[equilibrium]\nmoment = 0\n" + P, {"equilibrium.moment = 0", "(0, inf)"}},
        BadInput{"NegativeStressTolerance",
                 "[equilibrium]\nstress = -1e-5\n" + P,
                 {"equilibrium.stress = -1e-05", "(0, inf)"}},
        BadInput{"ZeroKineticTolerance", "[equilibrium]\nkinetic = 0\n" + P, {"equilibrium.kinetic = 0", "(0, inf)"}},
        BadInput{"EmptyOutputDirectory", "[output]\ndirectory = \"\"\n" + P, {"output.directory", "non-empty"}},
        BadInput{"OldOutputFileKey", "[output]\nfile = \"x.h5\"\n" + P, {"unknown key 'output.file'", "directory"}},
        BadInput{"ZeroTimeseriesEvery", "[output]\ntimeseries_every = 0\n" + P, {"output.timeseries_every = 0", "[1,"}},
        BadInput{"NegativeProgressSeconds",
                 "[output]\nprogress_seconds = -1\n" + P,
                 {"output.progress_seconds = -1", "[0, inf)"}},
        // Magnitudes and the scales derived from several keys (docs/SCENES.md, "Derived scales").
        BadInput{"HugeKN", "[material]\nK_N = 1e308\n" + P, {"material.K_N = 1e+308", "[1e-100, 1e+100]"}},
        BadInput{"HugeF0", "[material]\nF0 = 1e300\n" + P, {"material.F0 = 1e+300", "0 or [1e-100, 1e+100]"}},
        BadInput{"SubnormalDmin", "[grains]\nd_min = 5e-324\n" + P, {"grains.d_min", "[1e-100 grains.d_max"}},
        BadInput{"F0BeyondKN",
                 "[material]\nF0 = 1e7\n" + P,
                 {"material.F0 = 10000000", "[0, 1.6e+06]", "at most 0.1 T0", "kappa = a K_N / F0"}},
        BadInput{"SoftKN", "[material]\nK_N = 1e-3\n" + P, {"material.F0 = 1", "material.K_N = 0.001", "kappa"}},
        BadInput{"HugeMaxTime",
                 P + "max_time = 1e308\n",
                 {"program.max_time = 1e+308", "time steps", "at most 1e+13 steps", "(0, 7.906e+08] T0"}},
        BadInput{"SubnormalDtFraction",
                 "[numerics]\ndt_fraction = 5e-324\n" + P,
                 {"numerics.dt_fraction = 5e-324", "normal number above zero", "[1.265e-06, "}},
        BadInput{"TinyDtFraction",
                 "[numerics]\ndt_fraction = 1e-290\n" + P,
                 {"program.max_time = 20000", "numerics.dt_fraction = 1e-290", "a numerics.dt_fraction of at least"}},
        BadInput{"HugeSkin",
                 "[numerics]\nskin = 1e308\n" + P,
                 {"numerics.skin = 1e+308", "for these grains and D0", "sample.N is at most 100000000"}},
        BadInput{"HugeD0", "[material]\nD0 = 1e4\n" + P, {"material.D0 = 10000", "for these grains and skin"}},
        BadInput{"DuplicateType",
                 "[sample]\ntype = [\"type1\", \"type2\", \"type1\"]\n" + P,
                 {"sample.type lists \"type1\" twice", "sample.samples"}},
        BadInput{"HugeAggregationTime",
                 "[sample]\ntype = \"type2\"\naggregation_time = 1e308\n" + P,
                 {"sample.aggregation_time = 1e+308", "at most 1e+13 steps"}},
        BadInput{"HugeInertiaNumber",
                 "[numerics]\ninertia_number = 1e3\n" + P,
                 {"numerics.inertia_number = 1000", "in one time step", "at most 0.01"}},
        BadInput{"CohesionlessTopBeyondT0",
                 "[material]\nF0 = 0\n[program]\nP_over_KN = 1e-4\nP_over_KN_max = 100\n",
                 {"program.P_over_KN_max = 100", "at most 16", "time steps"}},
        BadInput{"TinyCellMass", "[numerics]\ncell_mass = 1e-320\n" + P, {"numerics.cell_mass", "at every pressure"}},
        BadInput{
            "HugeForceTolerance", "[equilibrium]\nforce = 1e308\n" + P, {"equilibrium.force = 1e+308", "(0, 1e+300]"}},
        BadInput{"StiffTangential",
                 "[material]\nK_T = 1e10\n" + P,
                 {"numerics.dt_fraction = 0.05", "set by material.K_T = 1e+10"}},
        BadInput{"NarrowRenderWidth", "[output]\nrender_width = 16\n" + P, {"output.render_width = 16", "[25, 16384]"}},
        BadInput{"FineMesh", "[analysis]\nmesh_per_a = 1e4\n" + P, {"analysis.mesh_per_a = 10000", "(0, 1024]"}}),
    [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace cohdem
