#include "scenarios/plate_load/config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "config_test_support.hpp"
#include "core/error.hpp"

namespace {

namespace fs = std::filesystem;
namespace sc = subgrade::scenarios;
using sc::PlateLoadConfig;
using subgrade::InputError;

fs::path presetPath(const std::string& name) {
  return fs::path(SUBGRADE_SOURCE_DIR) / "assets" / "presets" / (name + ".toml");
}

using namespace subgrade::scenarios::test;

TEST(PlateLoadConfig, DefaultsAreThePapersParameters) {
  const PlateLoadConfig c;
  // Paper 2.3: 1.0 m funnel, 1600 tiles 0.025 x 0.025 x 0.05 m, radii 0.008..0.012 m, layer 0.4 m.
  EXPECT_EQ(c.box_size, 1.0);
  EXPECT_EQ(c.tiles_nx, 40);
  EXPECT_EQ(c.tiles_ny, 40);
  EXPECT_EQ(c.box_size / c.tiles_nx, 0.025);
  EXPECT_EQ(c.tile_height, 0.05);
  EXPECT_EQ(c.r_min, 0.008);
  EXPECT_EQ(c.r_max, 0.012);
  EXPECT_EQ(c.layer_thickness, 0.4);
  // Table 1.
  for (const sc::MaterialConfig* m : {&c.particles, &c.tiles}) {
    EXPECT_EQ(m->density, 2650.0);
    EXPECT_EQ(m->young, 1.0e9);
    EXPECT_EQ(m->poisson, 0.25);
    EXPECT_EQ(m->friction, 0.577);
  }
  EXPECT_EQ(c.plate_material.density, 7800.0);
  EXPECT_EQ(c.plate_material.young, 210.0e9);
  EXPECT_EQ(c.plate_material.poisson, 0.25);
  EXPECT_EQ(c.walls.young, 210.0e9);
  EXPECT_EQ(c.walls.poisson, 0.25);
  EXPECT_EQ(c.walls.friction, 0.0);
  // Plate, foundation, load, time (2.3).
  EXPECT_EQ(c.plate_mass, 10.0);
  EXPECT_EQ(c.plate_diameter, 0.3);
  EXPECT_EQ(c.k1, 12500.0);
  EXPECT_EQ(c.k2, 6250.0);
  EXPECT_EQ(c.c2, 12500.0);
  EXPECT_LT(c.c1, 0.0);  // Maxwell dashpot off
  EXPECT_TRUE(std::isnan(c.kb1) && std::isnan(c.kb2) && std::isnan(c.cb1) && std::isnan(c.cb2));
  EXPECT_EQ(c.F_max, 17715.0);
  EXPECT_EQ(c.ramp_time, 1.78);
  EXPECT_EQ(c.gravity, 10.0);
  EXPECT_EQ(c.t_ref, 2.0);
  // 250 kPa on the 0.3 m plate: F_max / (pi 0.15^2) = 250.6 kPa; the paper rounds.
  EXPECT_NEAR(c.F_max / (std::numbers::pi * 0.15 * 0.15), 250.0e3, 1.0e3);
  EXPECT_TRUE(sc::validate(c).empty()) << joined(sc::validate(c));
}

TEST(PlateLoadConfig, PaperPresetEqualsTheDefaults) {
  const PlateLoadConfig c = sc::loadPlateLoadConfig(presetPath("paper"));
  EXPECT_EQ(sc::toToml(c), sc::toToml(PlateLoadConfig{}));
  EXPECT_EQ(sc::configFingerprint(c), sc::configFingerprint(PlateLoadConfig{}));
  // 55,000 spheres at porosity 0.40 (the earlier estimate), scaled by (1 - 0.38) / (1 - 0.40) for
  // the porosity a frictionless deposition reaches: 56,800.
  EXPECT_NEAR(sc::estimatedParticleCount(c), 55000.0 * 0.62 / 0.60, 500.0);
}

TEST(PlateLoadConfig, QuickAndTinyPresetsLoadAndValidate) {
  const PlateLoadConfig quick = sc::loadPlateLoadConfig(presetPath("quick"));
  EXPECT_TRUE(sc::validate(quick).empty()) << joined(sc::validate(quick));
  EXPECT_EQ(quick.r_min, 0.02);
  EXPECT_EQ(quick.r_max, 0.03);
  EXPECT_EQ(quick.box_size, 1.0);  // the paper's geometry and timeline
  EXPECT_EQ(quick.tiles_nx, 40);
  EXPECT_EQ(quick.F_max, 17715.0);
  EXPECT_EQ(quick.t_end, 5.0);
  EXPECT_NEAR(sc::estimatedParticleCount(quick), 3500.0, 100.0);

  const PlateLoadConfig tiny = sc::loadPlateLoadConfig(presetPath("tiny"));
  EXPECT_TRUE(sc::validate(tiny).empty()) << joined(sc::validate(tiny));
  EXPECT_EQ(tiny.box_size / tiny.tiles_nx, 0.025);  // the paper's tile, so its Burgers values
  EXPECT_EQ(tiny.t_ref, 0.6);
  EXPECT_LT(sc::estimatedParticleCount(tiny), 400.0);
}

TEST(PlateLoadConfig, EstimatedParticleCountUsesTheMeanCubedRadius) {
  PlateLoadConfig c;
  c.porosity_estimate = 0.40;  // the formula below uses 1 - 0.40 = 0.6
  // Independent check: E[r^3] by the midpoint rule over [r_min, r_max] (error ~ 1e-7 relative
  // with 1000 points; tolerance 1e-6).
  const int n = 1000;
  double mean_r3 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = c.r_min + (i + 0.5) / n * (c.r_max - c.r_min);
    mean_r3 += r * r * r / n;
  }
  const double expected = 0.4 * 1.0 * 0.6 / (4.0 / 3.0 * std::numbers::pi * mean_r3);
  EXPECT_NEAR(sc::estimatedParticleCount(c) / expected, 1.0, 1e-6);
  c.r_min = c.r_max = 0.01;  // equal radii
  EXPECT_NEAR(sc::estimatedParticleCount(c), 0.24 / (4.0 / 3.0 * std::numbers::pi * 1e-6), 1e-6);
}

TEST(PlateLoadConfig, FileValuesOverrideTheBaseAndIntegersAreAcceptedForDoubles) {
  PlateLoadConfig base;
  base.seed = 99;
  const fs::path p = writeTemp("override_base",
                               "[loading]\nF_max = 10000\n[materials.plate]\nyoung = 2e11\n"
                               "[plate]\nmesh = \"x/y.obj\"\n");
  const PlateLoadConfig c = sc::loadPlateLoadConfig(p, base);
  EXPECT_EQ(c.F_max, 10000.0);
  EXPECT_EQ(c.plate_material.young, 2e11);
  EXPECT_EQ(c.plate_mesh, "x/y.obj");
  EXPECT_EQ(c.seed, 99u);             // from the base
  EXPECT_EQ(c.particles.young, 1e9);  // untouched default
}

TEST(PlateLoadConfig, MissingFileIsAnIoErrorNamingThePath) {
  const fs::path p = fs::temp_directory_path() / "subgrade_no_such_config_file.toml";
  try {
    sc::loadPlateLoadConfig(p);
    FAIL() << "no exception";
  } catch (const subgrade::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

TEST(PlateLoadConfig, UnknownKeyGetsTheNearestKeyAsSuggestion) {
  const auto problems = loadProblems("unknown_key", "[particles]\nrmin = 0.01\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(anyContains(problems, "unknown key 'particles.rmin'")) << problems[0];
  EXPECT_TRUE(anyContains(problems, "did you mean 'particles.r_min'?")) << problems[0];
  EXPECT_TRUE(anyContains(problems, "unknown_key.toml:2:1")) << problems[0];
  // A key in the wrong section is answered with the same name in its section.
  const auto moved = loadProblems("moved_key", "[particles]\nF_max = 1.0\n");
  EXPECT_TRUE(anyContains(moved, "did you mean 'loading.F_max'?")) << joined(moved);
}

TEST(PlateLoadConfig, UnknownSectionGetsASuggestion) {
  const auto problems = loadProblems("unknown_section", "[partcles]\nr_min = 0.01\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(anyContains(problems, "unknown section 'partcles'")) << problems[0];
  EXPECT_TRUE(anyContains(problems, "did you mean 'particles'?")) << problems[0];
  const auto sub = loadProblems("unknown_subsection", "[materials.plat]\nyoung = 1.0\n");
  EXPECT_TRUE(anyContains(sub, "did you mean 'materials.plate'?")) << joined(sub);
}

TEST(PlateLoadConfig, WrongTypeNamesKeyValueAndExpectedType) {
  const auto str = loadProblems("type_string", "[particles]\nr_min = \"small\"\n");
  ASSERT_EQ(str.size(), 1u);
  EXPECT_TRUE(anyContains(str, "particles.r_min [m] = \"small\"")) << str[0];
  EXPECT_TRUE(anyContains(str, "wrong type (string): expected a number")) << str[0];
  const auto flt = loadProblems("type_float", "[geometry]\ntiles_nx = 40.5\n");
  ASSERT_EQ(flt.size(), 1u);
  EXPECT_TRUE(anyContains(flt, "geometry.tiles_nx [-] = 40.5")) << flt[0];
  EXPECT_TRUE(anyContains(flt, "wrong type (float): expected an integer")) << flt[0];
  const auto big = loadProblems("type_range", "[geometry]\ntiles_nx = 10000000000\n");
  EXPECT_TRUE(anyContains(big, "out of range")) << joined(big);
  const auto neg = loadProblems("type_seed", "[particles]\nseed = -1\n");
  EXPECT_TRUE(anyContains(neg, "particles.seed")) << joined(neg);
  const auto sec = loadProblems("type_section", "materials = 3\n");
  EXPECT_TRUE(anyContains(sec, "is a section, not a key")) << joined(sec);
}

TEST(PlateLoadConfig, SyntaxErrorGivesFileLineAndColumn) {
  const auto problems = loadProblems("syntax", "[geometry]\nbox_size = 1.0\ntiles_nx = = 4\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(anyContains(problems, "syntax.toml:3:")) << problems[0];
  EXPECT_TRUE(anyContains(problems, "TOML syntax error")) << problems[0];
}

TEST(PlateLoadConfig, EveryProblemOfAFileIsReportedAtOnce) {
  const auto problems = loadProblems(
      "three", "[particles]\nrmin = 0.01\nr_max = \"big\"\n[geometry]\ntiles_ny = 2.5\n");
  ASSERT_EQ(problems.size(), 3u) << joined(problems);
  // In file order (toml++ iterates keys alphabetically: geometry would come first).
  EXPECT_NE(problems[0].find("particles.rmin"), std::string::npos) << joined(problems);
  EXPECT_NE(problems[1].find("particles.r_max"), std::string::npos) << joined(problems);
  EXPECT_NE(problems[2].find("geometry.tiles_ny"), std::string::npos) << joined(problems);
  const auto walls = loadProblems("walls_density", "[materials.walls]\ndensity = 0.0\n");
  EXPECT_TRUE(anyContains(walls, "the walls are fixed")) << joined(walls);
}

TEST(PlateLoadConfig, OverridesSetEveryKindOfField) {
  PlateLoadConfig c;
  sc::applyOverride(c, "loading.F_max=10000");
  sc::applyOverride(c, "particles.seed=7");
  sc::applyOverride(c, " geometry.tiles_nx = 20 ");
  sc::applyOverride(c, "plate.mesh=assets/other plate.obj");
  sc::applyOverride(c, "materials.walls.friction=0.1");
  EXPECT_EQ(c.F_max, 10000.0);
  EXPECT_EQ(c.seed, 7u);
  EXPECT_EQ(c.tiles_nx, 20);
  EXPECT_EQ(c.plate_mesh, "assets/other plate.obj");
  EXPECT_EQ(c.walls.friction, 0.1);
}

TEST(PlateLoadConfig, BadOverridesAreRejectedAndLeaveTheConfigUnchanged) {
  auto problemOf = [](const std::string& assignment) {
    PlateLoadConfig c;
    try {
      sc::applyOverride(c, assignment);
    } catch (const InputError& e) {
      EXPECT_EQ(sc::toToml(c), sc::toToml(PlateLoadConfig{}));
      return joined(e.problems());
    }
    return std::string("accepted");
  };
  EXPECT_NE(problemOf("loading.Fmax=1").find("did you mean 'loading.F_max'?"), std::string::npos);
  const std::string text = problemOf("loading.F_max=10kN");
  EXPECT_NE(text.find("loading.F_max"), std::string::npos) << text;
  EXPECT_NE(text.find("'10kN'"), std::string::npos) << text;
  EXPECT_NE(problemOf("loading.F_max=").find("cannot parse"), std::string::npos);
  EXPECT_NE(problemOf("loading.F_max=1e999").find("out of the range"), std::string::npos);
  EXPECT_NE(problemOf("geometry.tiles_nx=1e2").find("as an integer"), std::string::npos);
  EXPECT_NE(problemOf("geometry.tiles_nx=40.0").find("as an integer"), std::string::npos);
  EXPECT_NE(problemOf("particles.seed=-1").find("integer >= 0"), std::string::npos);
  EXPECT_NE(problemOf("loading.F_max").find("key=value"), std::string::npos);

  // inf and nan parse, and validate() then names the key and its range.
  PlateLoadConfig c;
  sc::applyOverride(c, "particles.r_max=inf");
  sc::applyOverride(c, "loading.F_max=nan");
  EXPECT_TRUE(std::isinf(c.r_max));
  const auto problems = sc::validate(c);
  EXPECT_TRUE(anyContains(problems, "particles.r_max [m] = inf is invalid")) << joined(problems);
  EXPECT_TRUE(anyContains(problems, "loading.F_max [N] = nan is invalid")) << joined(problems);
}

TEST(PlateLoadConfig, ApplyOverridesReportsEveryBadOverride) {
  PlateLoadConfig c;
  try {
    sc::applyOverrides(c, {"loading.F_max=1", "particles.rmin=1", "geometry.tiles_nx=x"});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 2u) << joined(e.problems());
  }
  EXPECT_EQ(c.F_max, 17715.0);  // unchanged: nothing applied when any override is bad
}

TEST(PlateLoadConfig, BeddingModuliGiveThePapersPerTileValues) {
  PlateLoadConfig c;
  c.k1 = c.k2 = c.c2 = 1.0;  // to be replaced
  c.kb1 = 20.0e6;
  c.kb2 = 10.0e6;
  c.cb2 = 20.0e6;
  // Tile top area (1/40)^2 = 0.025^2 m^2, rounded twice in binary: 1e-15 relative.
  EXPECT_NEAR(sc::tileTopArea(c), 0.025 * 0.025, 1e-15 * 0.025 * 0.025);
  const auto p = sc::tileBurgersParams(c);
  EXPECT_NEAR(p.k1, 12500.0, 1e-9);  // 20e6 * 0.025^2
  EXPECT_NEAR(p.k2, 6250.0, 1e-9);   // 10e6 * 0.025^2
  EXPECT_NEAR(p.c2, 12500.0, 1e-9);  // 20e6 * 0.025^2
  EXPECT_EQ(p.c1, -1.0);             // cb1 unset: the per-tile c1 (off)
  EXPECT_TRUE(sc::validate(c).empty()) << joined(sc::validate(c));
  c.cb1 = -5.0;  // negative bedding damping: off
  EXPECT_LT(sc::tileBurgersParams(c).c1, 0.0);
  // Without bedding moduli the per-tile values pass through.
  const auto d = sc::tileBurgersParams(PlateLoadConfig{});
  EXPECT_EQ(d.k1, 12500.0);
  EXPECT_EQ(d.k2, 6250.0);
  EXPECT_EQ(d.c2, 12500.0);
}

TEST(PlateLoadConfig, ValidateCatchesRadiusProblems) {
  PlateLoadConfig c;
  c.r_min = 0.012;
  c.r_max = 0.008;
  EXPECT_TRUE(anyContains(sc::validate(c), "radius range inverted"));
  c = PlateLoadConfig{};
  c.r_min = -0.001;
  auto problems = sc::validate(c);
  EXPECT_TRUE(anyContains(problems, "particles.r_min [m] = -0.001 is invalid: allowed finite > 0"))
      << joined(problems);
  c = PlateLoadConfig{};
  c.r_max = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(anyContains(sc::validate(c), "particles.r_max [m] = nan"));
  c = PlateLoadConfig{};
  c.layer_thickness = 0.02;  // < 2 r_max
  EXPECT_TRUE(anyContains(sc::validate(c), "particles.layer_thickness [m] = 0.02"));
}

TEST(PlateLoadConfig, ValidateCatchesBadTimes) {
  PlateLoadConfig c;
  c.t_ref = 1.0;  // before t_plate = 1.5
  EXPECT_TRUE(
      anyContains(sc::validate(c), "time.t_ref [s] = 1 is invalid: allowed > time.t_plate"));
  c = PlateLoadConfig{};
  c.t_end = 1.9;
  EXPECT_TRUE(anyContains(sc::validate(c), "loading.t_end [s] = 1.9"));
  c = PlateLoadConfig{};
  c.t_end = 3.0;  // F_max is reached at 2 + 1.78 s
  EXPECT_TRUE(anyContains(sc::validate(c), "t_ref + loading.ramp_time"));
  c.t_end = 3.78;  // the end of the ramp as typed: 2.0 + 1.78 rounds to 3.7800000000000002
  EXPECT_TRUE(sc::validate(c).empty()) << joined(sc::validate(c));
  c.t_end = 3.7799;
  EXPECT_TRUE(anyContains(sc::validate(c), "t_ref + loading.ramp_time"));
  c = PlateLoadConfig{};
  c.seating_stress = 3e5;  // above the final 250 kPa
  EXPECT_TRUE(
      anyContains(sc::validate(c),
                  "loading.seating_stress [Pa] = 3e+05 is invalid: allowed < the final stress"));
  c = PlateLoadConfig{};
  c.seating_stress = 1e4;
  c.t_end = 3.9;  // F_max is reached at 2 + 1.78 + 0.3 s
  EXPECT_TRUE(anyContains(sc::validate(c), "loading.ramp_time + loading.seating_time = 4.08"));
  c.t_end = 5.0;
  EXPECT_TRUE(sc::validate(c).empty()) << joined(sc::validate(c));
  c.protocol = sc::LoadingProtocol::Din18134;
  EXPECT_TRUE(anyContains(sc::validate(c), "its preload is loading.din_preload"));
  c = PlateLoadConfig{};
  c.dt = -1e-6;
  c.dt_fraction = 1.5;
  c.threads = 0;
  const auto problems = sc::validate(c);
  EXPECT_EQ(problems.size(), 3u) << joined(problems);
  EXPECT_TRUE(anyContains(problems, "time.dt [s]"));
  EXPECT_TRUE(anyContains(problems, "time.dt_fraction [-] = 1.5"));
  EXPECT_TRUE(anyContains(problems, "output.threads [-] = 0"));
}

TEST(PlateLoadConfig, ValidateCatchesTilesAndPlateThatDoNotFit) {
  PlateLoadConfig c;
  c.tiles_nx = 0;
  auto problems = sc::validate(c);
  EXPECT_TRUE(anyContains(problems, "geometry.tiles_nx [-] = 0 is invalid")) << joined(problems);
  c = PlateLoadConfig{};
  c.tiles_nx = c.tiles_ny = 2000;  // 4 million tiles
  EXPECT_TRUE(anyContains(sc::validate(c), "at most 1000000 tiles"));
  c = PlateLoadConfig{};
  c.box_size = 0.25;  // smaller than the 0.3 m plate
  EXPECT_TRUE(anyContains(sc::validate(c), "plate.diameter [m] = 0.3 is invalid"));
  c = PlateLoadConfig{};
  c.tile_height = 0.0;
  EXPECT_TRUE(anyContains(sc::validate(c), "geometry.tile_height [m] = 0"));
}

TEST(PlateLoadConfig, PoissonFollowsTheContactLawsRule) {
  // One rule in one place (rheology::validPoisson): 0.5, the incompressible limit, is accepted by
  // the config exactly when the contact law accepts it.
  for (double nu : {-0.99, 0.0, 0.5, 0.500001, -1.0}) {
    PlateLoadConfig c;
    c.tiles.poisson = nu;
    subgrade::rheology::HertzMaterial m;
    m.poisson = nu;
    EXPECT_EQ(sc::validate(c).empty(), subgrade::rheology::validate(m).empty()) << "nu = " << nu;
  }
}

TEST(PlateLoadConfig, RollingAndDepositionKeysAreValidated) {
  PlateLoadConfig c;
  c.eta = -0.1;
  c.kr = -1.0;
  c.ktw = std::numeric_limits<double>::quiet_NaN();
  c.deposition_friction = -0.2;
  c.deposition_rolling_friction = -0.3;
  const auto problems = sc::validate(c);
  EXPECT_EQ(problems.size(), 5u) << joined(problems);
  EXPECT_TRUE(anyContains(problems, "materials.eta [-] = -0.1"));
  EXPECT_TRUE(anyContains(problems, "materials.kr [N m/rad] = -1"));
  EXPECT_TRUE(anyContains(problems, "materials.ktw [N m/rad] = nan"));
  EXPECT_TRUE(anyContains(problems, "particles.deposition_friction [-] = -0.2"));
  EXPECT_TRUE(anyContains(problems, "particles.deposition_rolling_friction [-] = -0.3"));
  EXPECT_EQ(sc::parseRollingModel("epsd2"), subgrade::rheology::RollingModel::Epsd2);
  EXPECT_EQ(sc::parseRollingModel("yade"), subgrade::rheology::RollingModel::YadeMindlin);
  EXPECT_EQ(sc::parseRollingModel("none"), subgrade::rheology::RollingModel::None);
  EXPECT_FALSE(sc::parseRollingModel("Yade").has_value());
}

TEST(PlateLoadConfig, ValidateCatchesMaterialAndFoundationProblems) {
  PlateLoadConfig c;
  c.particles.poisson = 0.51;
  c.walls.friction = -0.1;
  c.restitution = 0.0;
  c.c2 = 0.0;  // ambiguous: the rheology rules reject it
  c.kb2 = -1.0;
  c.plate_mesh.clear();
  // c2 = 0 is not reported here: with a bedding modulus invalid, the effective per-tile values
  // are undefined, so the rheology check waits until kb2 is fixed.
  const auto problems = sc::validate(c);
  EXPECT_EQ(problems.size(), 5u) << joined(problems);
  EXPECT_TRUE(anyContains(problems,
                          "materials.particles.poisson [-] = 0.51 is invalid: allowed (-1, 0.5]"));
  EXPECT_TRUE(anyContains(problems, "materials.walls.friction [-] = -0.1"));
  EXPECT_TRUE(
      anyContains(problems, "materials.restitution [-] = 0 is invalid: allowed in [0.01, 1]"));
  EXPECT_TRUE(anyContains(problems, "foundation.kb2 [N/m^3] = -1"));
  EXPECT_TRUE(anyContains(problems, "plate.mesh"));
  c = PlateLoadConfig{};
  c.c2 = 0.0;
  EXPECT_TRUE(anyContains(sc::validate(c), "foundation.c2"));
  c = PlateLoadConfig{};
  c.cb2 = 0.0;
  EXPECT_TRUE(anyContains(sc::validate(c), "foundation.cb2 [N s/m^3] = 0"));
  c = PlateLoadConfig{};
  c.release_time = -0.1;
  const auto p2 = sc::validate(c);
  EXPECT_EQ(p2.size(), 1u) << joined(p2);
  EXPECT_TRUE(
      anyContains(p2, "foundation.release_time [s] = -0.1 is invalid: allowed finite >= 0"));
  c.release_time = std::numeric_limits<double>::quiet_NaN();
  c.face_radius = sc::FaceRadius::Yade;
  EXPECT_TRUE(anyContains(sc::validate(c), "foundation.release_time [s] = nan"));
  EXPECT_EQ(PlateLoadConfig{}.release_time,
            0.2);  // not in the paper: docs/validation.md, "Release onto the supports"
  EXPECT_EQ(PlateLoadConfig{}.face_radius, sc::FaceRadius::Hertz);
}

TEST(PlateLoadConfig, TomlRoundTripIsExact) {
  PlateLoadConfig c;
  c.r_min = 0.1 + 0.2;  // 0.30000000000000004
  c.r_max = 1.0 / 3.0;
  c.box_size = 123456789.123456789;
  c.gravity = 5e-324;  // smallest subnormal
  c.dt = -0.0;
  c.k1 = std::numeric_limits<double>::infinity();
  c.kb2 = 2.0e7;
  c.tiles_nx = -7;
  c.seed = 9223372036854775807ull;
  c.plate_mesh = "dir with \"quotes\"\\and\tTab/plate.obj";
  c.particles.young = 2650.0;  // integral double stays a float in TOML
  c.tiles.young = 1.0e22;
  c.walls.young = 1.5e-5;
  const std::string text = sc::toToml(c);
  const PlateLoadConfig back = sc::loadPlateLoadConfig(writeTemp("roundtrip", text));
  EXPECT_EQ(sc::toToml(back), text);
  EXPECT_EQ(back.r_min, c.r_min);
  EXPECT_EQ(back.r_max, c.r_max);
  EXPECT_EQ(back.box_size, c.box_size);
  EXPECT_EQ(back.gravity, c.gravity);
  EXPECT_TRUE(std::signbit(back.dt));
  EXPECT_TRUE(std::isinf(back.k1));
  EXPECT_TRUE(std::isnan(back.kb1));
  EXPECT_EQ(back.kb2, 2.0e7);
  EXPECT_EQ(back.tiles_nx, -7);
  EXPECT_EQ(back.seed, c.seed);
  EXPECT_EQ(back.plate_mesh, c.plate_mesh);
  EXPECT_EQ(back.tiles.young, 1.0e22);
  EXPECT_EQ(back.walls.young, 1.5e-5);
  EXPECT_NE(text.find("young = 2650.0"), std::string::npos);
  EXPECT_NE(text.find("young = 1e22"), std::string::npos);  // exponent without "+" and zeros
  EXPECT_NE(text.find("# [m] smallest radius"), std::string::npos);  // unit and description
}

TEST(PlateLoadConfig, ConfigKeysListEveryKeyWithUnitAndDefault) {
  const auto keys = sc::configKeys();
  const std::string text = sc::toToml(PlateLoadConfig{});
  ASSERT_GE(keys.size(), 50u);
  for (const auto& k : keys) {
    EXPECT_EQ(k.unit.front(), '[') << k.key;
    EXPECT_FALSE(k.description.empty()) << k.key;
    // Each key's override with its own default text is accepted and changes nothing.
    PlateLoadConfig c;
    const bool quoted = !k.default_value.empty() && k.default_value.front() == '"';  // string keys
    const std::string value =
        quoted ? k.default_value.substr(1, k.default_value.size() - 2) : k.default_value;
    sc::applyOverride(c, k.key + "=" + value);
    EXPECT_EQ(sc::configFingerprint(c), sc::configFingerprint(PlateLoadConfig{})) << k.key;
  }
  EXPECT_EQ(keys.front().key, "geometry.box_size");
  bool found = false;
  for (const auto& k : keys) {
    if (k.key == "particles.r_min") {
      found = true;
      EXPECT_EQ(k.default_value, "0.008");
      EXPECT_EQ(k.unit, "[m]");
    }
  }
  EXPECT_TRUE(found);
}

TEST(PlateLoadConfig, FingerprintIsStableAndChangesWithAnyValue) {
  const PlateLoadConfig a;
  const std::string f = sc::configFingerprint(a);
  EXPECT_EQ(f.size(), 16u);
  EXPECT_EQ(f.find_first_not_of("0123456789abcdef"), std::string::npos) << f;
  EXPECT_EQ(sc::configFingerprint(PlateLoadConfig{}), f);
  PlateLoadConfig b;
  b.r_min = std::nextafter(b.r_min, 1.0);  // one ulp
  EXPECT_NE(sc::configFingerprint(b), f);
  PlateLoadConfig d;
  d.seed = 2;
  EXPECT_NE(sc::configFingerprint(d), f);
  PlateLoadConfig m;
  m.plate_mesh += " ";
  EXPECT_NE(sc::configFingerprint(m), f);
}

}  // namespace

TEST(PlateLoadConfig, ValidateBoundsAbsurdlyLargeSizesAndParticleCounts) {
  // Tried from outside: these aborted the program (exit 134) in the packing's assert.
  PlateLoadConfig c;
  c.layer_thickness = 1e308;
  auto problems = sc::validate(c);
  EXPECT_TRUE(
      anyContains(problems,
                  "particles.layer_thickness [m] = 1e+308 is invalid: allowed at most 4e+06 "
                  "particles.r_min = 32000 m (the sweep-and-prune broadphase"))
      << joined(problems);
  c = PlateLoadConfig{};
  c.box_size = 1e308;
  problems = sc::validate(c);
  EXPECT_TRUE(anyContains(problems, "geometry.box_size [m] = 1e+308 is invalid: allowed at most"))
      << joined(problems);
  EXPECT_TRUE(anyContains(problems, "particles: allowed at most")) << joined(problems);
  c = PlateLoadConfig{};
  c.tile_height = 1e300;
  EXPECT_TRUE(anyContains(sc::validate(c),
                          "geometry.tile_height [m] = 1e+300 is invalid: allowed at most"));
  // Finite sizes inside the broadphase's span but far beyond any machine: 1.4e11 particles of
  // r = 1 mm in a 10 m box, 10 m deep: beyond the 32-bit ids, whatever the machine.
  c = PlateLoadConfig{};
  c.r_min = c.r_max = 0.001;
  c.box_size = 10.0;
  c.layer_thickness = 10.0;
  problems = sc::validate(c);
  ASSERT_EQ(problems.size(), 1u) << joined(problems);
  EXPECT_TRUE(anyContains(problems, "gives about 1.48e+11 particles: allowed at most"))
      << joined(problems);
  // The paper's 55,000 particles pass.
  EXPECT_TRUE(sc::validate(PlateLoadConfig{}).empty());
}

TEST(PlateLoadConfig, DinProtocolBadInputGivesOneLineEach) {
  PlateLoadConfig din;
  din.protocol = sc::LoadingProtocol::Din18134;
  EXPECT_TRUE(sc::validate(din).empty()) << joined(sc::validate(din));
  // din18134 ends with its schedule: the ramp's t_end is not checked (here it lies before t_ref).
  din.t_end = 1.0;
  EXPECT_TRUE(sc::validate(din).empty()) << joined(sc::validate(din));

  struct Case {
    void (*set)(PlateLoadConfig&);
    const char* expected;
  };
  const Case cases[] = {
      {[](PlateLoadConfig& c) { c.din_steps = 2; },
       "loading.din_steps [-] = 2 is invalid: allowed an integer in [3, 10000]"},
      {[](PlateLoadConfig& c) { c.din_hold = 0.0; },
       "loading.din_hold [s] = 0 is invalid: allowed finite > 0"},
      {[](PlateLoadConfig& c) { c.din_change_time = -0.1; },
       "loading.din_change_time [s] = -0.1 is invalid"},
      {[](PlateLoadConfig& c) { c.din_sigma_max = 5000.0; },
       "loading.din_sigma_max [Pa] = 5000 is invalid: allowed > loading.din_preload = 10000"},
      {[](PlateLoadConfig& c) {
         c.din_sigma_max = 5.0e4;
       },  // the first of 6 steps: 8.3 kPa < 10 kPa
       "loading.din_sigma_max [Pa] = 50000 is invalid: allowed > max(loading.din_steps, 4) x "
       "loading.din_preload = 60000"},
      {[](PlateLoadConfig& c) { c.din_failure_settlement = 0.0; },
       "loading.din_failure_settlement [m] = 0"},
  };
  for (const auto& k : cases) {
    PlateLoadConfig c;
    c.protocol = sc::LoadingProtocol::Din18134;
    k.set(c);
    const auto problems = sc::validate(c);
    EXPECT_EQ(problems.size(), 1u) << joined(problems);
    EXPECT_TRUE(anyContains(problems, k.expected)) << joined(problems);
  }
  // The ramp protocol (the default) still checks its t_end.
  PlateLoadConfig ramp;
  EXPECT_EQ(ramp.protocol, sc::LoadingProtocol::Ramp);
  ramp.t_end = 1.0;
  EXPECT_TRUE(anyContains(sc::validate(ramp), "loading.t_end [s] = 1"));
}
