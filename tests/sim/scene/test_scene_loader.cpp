// Scene file loading (docs/scene.md): defaults are the reference case (docs/scene.md,
// section 3), every class of bad input is an InputError naming file, key and value, --set
// overrides go through the same checks, and scene_to_toml loads back to the same Scene.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "common/folder_test.hpp"
#include "sim/model/errors.hpp"
#include "sim/scene/scene_loader.hpp"

namespace chainscope::sim {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() : path_(chainscope::testing::fresh_test_folder()) {}
  ~TempDir() { fs::remove_all(path_); }
  fs::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::ofstream(p) << text;
    return p;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Loads `text` and expects an InputError whose message contains every one of `parts`.
void expect_error(const std::string& text, std::initializer_list<std::string> parts,
                  const std::vector<std::string>& overrides = {}) {
  try {
    (void)load_scene_string(text, "bad.toml", {}, overrides);
    ADD_FAILURE() << "no InputError for:\n" << text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& part : parts) EXPECT_NE(what.find(part), std::string::npos) << "`" << part << "` not in: " << what;
  }
}

void expect_same_material(const Material& a, const Material& b) {
  EXPECT_EQ(a.youngs_modulus, b.youngs_modulus);
  EXPECT_EQ(a.poisson_ratio, b.poisson_ratio);
  EXPECT_EQ(a.density, b.density);
}

// Field-by-field, exact: a round trip must not lose a bit.
void expect_same_scene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.cell.width, b.cell.width);
  EXPECT_EQ(a.cell.height, b.cell.height);
  EXPECT_EQ(a.grains.packing_fraction, b.grains.packing_fraction);
  EXPECT_EQ(a.grains.diameters, b.grains.diameters);
  EXPECT_EQ(a.grains.number_ratio, b.grains.number_ratio);
  EXPECT_EQ(a.grains.thickness, b.grains.thickness);
  EXPECT_EQ(a.grains.material, b.grains.material);
  EXPECT_EQ(a.grains.seed, b.grains.seed);
  EXPECT_EQ(a.grains.file, b.grains.file);
  EXPECT_EQ(a.intruder.enabled, b.intruder.enabled);
  EXPECT_EQ(a.intruder.diameter, b.intruder.diameter);
  EXPECT_EQ(a.intruder.thickness, b.intruder.thickness);
  EXPECT_EQ(a.intruder.material, b.intruder.material);
  EXPECT_EQ(a.intruder.start, b.intruder.start);
  EXPECT_EQ(a.intruder.end, b.intruder.end);
  EXPECT_EQ(a.intruder.speed, b.intruder.speed);
  EXPECT_EQ(a.walls.material, b.walls.material);
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (const auto& [name, m] : a.materials) {
    ASSERT_TRUE(b.materials.count(name)) << name;
    expect_same_material(m, b.materials.at(name));
  }
  for (const auto& [pa, pb] : {std::pair{a.contacts.grain_grain, b.contacts.grain_grain},
                               std::pair{a.contacts.grain_intruder, b.contacts.grain_intruder},
                               std::pair{a.contacts.grain_wall, b.contacts.grain_wall}}) {
    EXPECT_EQ(pa.restitution, pb.restitution);
    EXPECT_EQ(pa.friction, pb.friction);
  }
  EXPECT_EQ(a.basal.grain_dynamic, b.basal.grain_dynamic);
  EXPECT_EQ(a.basal.grain_static, b.basal.grain_static);
  EXPECT_EQ(a.basal.intruder_dynamic, b.basal.intruder_dynamic);
  EXPECT_EQ(a.basal.threshold_speed, b.basal.threshold_speed);
  EXPECT_EQ(a.basal.gravity, b.basal.gravity);
  EXPECT_EQ(a.basal.scale, b.basal.scale);
  EXPECT_EQ(a.basal.rule, b.basal.rule);
  EXPECT_EQ(a.basal.creep_time, b.basal.creep_time);
  EXPECT_EQ(a.speed.sleep_creep_speed, b.speed.sleep_creep_speed);
  EXPECT_EQ(a.run.dt, b.run.dt);
  EXPECT_EQ(a.run.dt_safety, b.run.dt_safety);
  EXPECT_EQ(a.run.duration, b.run.duration);
  EXPECT_EQ(a.run.relax_time, b.run.relax_time);
  EXPECT_EQ(a.run.threads, b.run.threads);
  EXPECT_EQ(a.run.frame_interval, b.run.frame_interval);
  EXPECT_EQ(a.run.drag_interval, b.run.drag_interval);
  EXPECT_EQ(a.run.skin, b.run.skin);
  EXPECT_EQ(a.run.max_overlap, b.run.max_overlap);
  EXPECT_EQ(a.output.frames, b.output.frames);
  EXPECT_EQ(a.output.contacts, b.output.contacts);
  EXPECT_EQ(a.output.events, b.output.events);
}

// --- defaults -----------------------------------------------------------------------------

TEST(SceneLoader, EmptyFileIsTheReferenceCase) {
  const Scene s = load_scene_string("", "empty.toml");
  // Values typed from the reference study's base case, not from scene.hpp.
  EXPECT_DOUBLE_EQ(s.cell.width, 0.400);
  EXPECT_DOUBLE_EQ(s.cell.height, 0.400);
  EXPECT_DOUBLE_EQ(s.grains.diameters[0], 0.004);
  EXPECT_DOUBLE_EQ(s.grains.diameters[1], 0.005);
  EXPECT_DOUBLE_EQ(s.grains.number_ratio[1] / s.grains.number_ratio[0], 0.64);
  EXPECT_DOUBLE_EQ(s.grains.thickness, 0.0032);
  EXPECT_DOUBLE_EQ(s.grains.packing_fraction, 0.76);
  EXPECT_TRUE(s.grains.file.empty());
  const Material& pu = s.material(s.grains.material);
  EXPECT_DOUBLE_EQ(pu.youngs_modulus, 4.14e6);
  EXPECT_DOUBLE_EQ(pu.poisson_ratio, 0.5);
  EXPECT_DOUBLE_EQ(pu.density, 1280);
  EXPECT_TRUE(s.intruder.enabled);
  EXPECT_DOUBLE_EQ(s.intruder.diameter, 0.016);
  EXPECT_DOUBLE_EQ(s.intruder.thickness, 0.0036);
  const Material& steel = s.material(s.intruder.material);
  EXPECT_DOUBLE_EQ(steel.youngs_modulus, 1.96e9);
  EXPECT_DOUBLE_EQ(steel.poisson_ratio, 0.29);
  EXPECT_DOUBLE_EQ(steel.density, 7800);
  EXPECT_DOUBLE_EQ(s.intruder.start.x(), -0.160);
  EXPECT_DOUBLE_EQ(s.intruder.start.y(), 0.0);
  EXPECT_DOUBLE_EQ(s.intruder.end.x(), 0.160);
  EXPECT_DOUBLE_EQ(s.intruder.end.y(), 0.0);
  EXPECT_DOUBLE_EQ(s.intruder.speed, 2.7e-3);
  const Material& glass = s.material(s.walls.material);
  EXPECT_DOUBLE_EQ(glass.youngs_modulus, 0.64e11);
  EXPECT_DOUBLE_EQ(glass.poisson_ratio, 0.23);
  EXPECT_DOUBLE_EQ(glass.density, 2500);
  EXPECT_DOUBLE_EQ(s.contacts.grain_grain.restitution, 0.3);
  EXPECT_DOUBLE_EQ(s.contacts.grain_intruder.restitution, 0.7);
  EXPECT_DOUBLE_EQ(s.contacts.grain_wall.restitution, 0.7);
  EXPECT_DOUBLE_EQ(s.contacts.grain_grain.friction, 1.2);
  EXPECT_DOUBLE_EQ(s.contacts.grain_intruder.friction, 1.8);
  EXPECT_DOUBLE_EQ(s.contacts.grain_wall.friction, 0.4);
  EXPECT_DOUBLE_EQ(s.basal.intruder_dynamic, 0.7);
  EXPECT_DOUBLE_EQ(s.basal.grain_dynamic, 0.4);
  EXPECT_DOUBLE_EQ(s.basal.grain_static, 0.7);
  EXPECT_DOUBLE_EQ(s.basal.threshold_speed, 5e-4);
  EXPECT_DOUBLE_EQ(s.basal.gravity, 9.81);
  EXPECT_DOUBLE_EQ(s.basal.scale, 1.0);
  ASSERT_TRUE(s.run.dt.has_value());
  EXPECT_DOUBLE_EQ(*s.run.dt, 3.2e-6);
  EXPECT_FALSE(s.run.duration.has_value());  // "travel"
  EXPECT_EQ(s.run.threads, 0);
  EXPECT_DOUBLE_EQ(s.run.frame_interval, 0.01);
  EXPECT_DOUBLE_EQ(s.run.drag_interval, 0.001);
  EXPECT_DOUBLE_EQ(s.run.relax_time, 1.0);
  EXPECT_TRUE(s.output.frames && s.output.contacts && s.output.events);
  EXPECT_EQ(s.grains.seed, 1u);
  EXPECT_DOUBLE_EQ(s.mean_grain_diameter(), 0.0045);
  EXPECT_TRUE(s.base_dir.empty());
  expect_same_scene(s, Scene{});
}

TEST(SceneLoader, EveryReferenceValueWrittenOutLoadsToTheDefaults) {
  // Every key of every section with its reference value: the same scene as an empty file.
  const char* full = R"(
[cell]
width = 0.400
height = 0.400
[grains]
packing_fraction = 0.76
diameters = [0.004, 0.005]
number_ratio = [1.0, 0.64]
thickness = 0.0032
material = "polyurethane"
seed = 1
file = ""
[intruder]
enabled = true
diameter = 0.016
thickness = 0.0036
material = "steel"
start = [-0.160, 0.0]
end = [0.160, 0.0]
speed = 0.0027
[walls]
material = "glass"
[materials.polyurethane]
youngs_modulus = 4.14e6
poisson_ratio = 0.5
density = 1280.0
[materials.steel]
youngs_modulus = 1.96e9
poisson_ratio = 0.29
density = 7800.0
[materials.glass]
youngs_modulus = 0.64e11
poisson_ratio = 0.23
density = 2500.0
[contacts]
grain_grain = { restitution = 0.3, friction = 1.2 }
grain_intruder = { restitution = 0.7, friction = 1.8 }
grain_wall = { restitution = 0.7, friction = 0.4 }
[basal]
grain_dynamic = 0.4
grain_static = 0.7
intruder_dynamic = 0.7
threshold_speed = 5e-4
gravity = 9.81
scale = 1.0
[run]
dt = 3.2e-6
duration = "travel"
relax_time = 1.0
threads = 0
frame_interval = 0.01
drag_interval = 0.001
[output]
frames = true
contacts = true
events = true
)";
  expect_same_scene(load_scene_string(full, "reference.toml"), Scene{});
}

TEST(SceneLoader, IntegersAreAcceptedWhereFloatsAreWanted) {
  const Scene s = load_scene_string(
      "[cell]\nwidth = 2\nheight = 4\n[intruder]\nstart = [0, 0]\nend = [0, 1]\n[basal]\nscale = 0\n", "int.toml");
  EXPECT_EQ(s.cell.width, 2.0);
  EXPECT_EQ(s.cell.height, 4.0);
  EXPECT_EQ(s.intruder.end.y(), 1.0);
  EXPECT_EQ(s.basal.scale, 0.0);
}

TEST(SceneLoader, LoadFileSetsBaseDirAndMissingFileIsAnInputError) {
  TempDir dir;
  const auto path = dir.write("empty.toml", "");
  const Scene s = load_scene_file(path);
  EXPECT_EQ(fs::weakly_canonical(s.base_dir), fs::weakly_canonical(dir.path()));
  expect_same_scene(s, Scene{});
  try {
    (void)load_scene_file(dir.path() / "nope.toml");
    FAIL() << "no error for a missing scene file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.toml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
}

// --- errors ------------------------------------------------------------------------------

TEST(SceneLoaderErrors, UnknownKeySuggestsTheClosestKnownKey) {
  expect_error("[basal]\nscael = 0.1\n", {"bad.toml:2:", "basal.scael", "0.1", "did you mean `basal.scale`?"});
  expect_error("[run]\nframe_intervall = 0.02\n", {"run.frame_intervall", "did you mean `run.frame_interval`?"});
  expect_error("[contacts]\ngrain_grain = { restitusion = 0.5 }\n",
               {"contacts.grain_grain.restitusion", "did you mean `contacts.grain_grain.restitution`?"});
  expect_error("[basel]\nscale = 0.1\n", {"basel", "did you mean `basal`?"});
  // A key in the wrong section points to where it lives.
  expect_error("scale = 0.5\n", {"`scale`", "0.5", "did you mean `basal.scale`?"});
  expect_error("[materials.steel]\ndensty = 7000\n", {"materials.steel.densty", "did you mean `materials.steel.density`?"});
  // Nothing close: no silly suggestion, but the list of keys.
  expect_error("[cell]\nbanana = 1\n", {"cell.banana", "width, height"});
}

TEST(SceneLoaderErrors, WrongTypesNameKeyValueAndExpectedType) {
  expect_error("[cell]\nwidth = \"wide\"\n", {"bad.toml:2:", "cell.width", "\"wide\"", "a number", "a string"});
  expect_error("[grains]\nseed = 1.5\n", {"grains.seed", "1.5", "integer"});
  expect_error("[grains]\ndiameters = 0.004\n", {"grains.diameters", "0.004", "array of two numbers"});
  expect_error("[grains]\ndiameters = [0.004]\n", {"grains.diameters", "[0.004]", "two numbers"});
  expect_error("[grains]\nnumber_ratio = [1, \"x\"]\n", {"grains.number_ratio", "[1, \"x\"]", "a string"});
  expect_error("[grains]\nmaterial = 3\n", {"grains.material", "3", "a string"});
  expect_error("[output]\nframes = 1\n", {"output.frames", "1", "true or false"});
  expect_error("[intruder]\nenabled = \"yes\"\n", {"intruder.enabled", "\"yes\"", "true or false"});
  expect_error("cell = 3\n", {"`cell`", "3", "table"});
  expect_error("[contacts]\ngrain_wall = 0.7\n", {"contacts.grain_wall", "0.7", "table"});
  expect_error("[run]\nthreads = 2.0\n", {"run.threads", "2.0", "integer"});
  expect_error("[basal]\nrule = 1\n", {"basal.rule", "1", "one of \"coulomb\", \"stop\", \"creep\""});
}

struct RangeCase {
  const char* toml;
  const char* key;
  const char* value;
  const char* allowed;
};

void PrintTo(const RangeCase& c, std::ostream* os) { *os << c.key << " = " << c.value; }

class SceneLoaderRange : public ::testing::TestWithParam<RangeCase> {};

TEST_P(SceneLoaderRange, OutOfRangeValueNamesKeyValueAndAllowedRange) {
  const auto& c = GetParam();
  expect_error(c.toml, {"bad.toml:", c.key, c.value, c.allowed});
}

INSTANTIATE_TEST_SUITE_P(
    Keys, SceneLoaderRange,
    ::testing::Values(
        RangeCase{"[cell]\nwidth = 0\n", "cell.width", "= 0 ", "> 0"},
        RangeCase{"[cell]\nheight = -0.4\n", "cell.height", "-0.4", "> 0"},
        RangeCase{"[grains]\npacking_fraction = 0.9\n", "grains.packing_fraction", "0.9", "cannot be packed"},
        RangeCase{"[grains]\npacking_fraction = 0.0\n", "grains.packing_fraction", "0.0", "(0, 0.84]"},
        RangeCase{"[grains]\ndiameters = [0.005, 0.004]\n", "grains.diameters", "[0.005, 0.004]", "<="},
        RangeCase{"[grains]\ndiameters = [0.0, 0.004]\n", "grains.diameters", "[0.0, 0.004]", "> 0"},
        RangeCase{"[grains]\nnumber_ratio = [0, 0]\n", "grains.number_ratio", "[0, 0]", "at least one"},
        RangeCase{"[grains]\nnumber_ratio = [-1, 1]\n", "grains.number_ratio", "[-1, 1]", ">= 0"},
        RangeCase{"[grains]\nthickness = -0.003\n", "grains.thickness", "-0.003", "> 0"},
        RangeCase{"[grains]\nseed = -1\n", "grains.seed", "-1", ">= 0"},
        RangeCase{"[intruder]\ndiameter = 0\n", "intruder.diameter", "0", "> 0"},
        RangeCase{"[intruder]\nthickness = 0\n", "intruder.thickness", "0", "> 0"},
        RangeCase{"[intruder]\nspeed = -0.0027\n", "intruder.speed", "-0.0027", "> 0"},
        RangeCase{"[intruder]\nend = [-0.16, 0.0]\n", "intruder.end", "[-0.16, 0.0]", "equals intruder.start"},
        RangeCase{"[intruder]\nstart = [-0.195, 0.0]\n", "intruder.start", "[-0.195, 0.0]", "|x| < 0.192"},
        RangeCase{"[intruder]\nend = [0.1, 0.3]\n", "intruder.end", "[0.1, 0.3]", "outside"},
        RangeCase{"[materials.steel]\npoisson_ratio = 0.6\n", "materials.steel.poisson_ratio", "0.6", "(-1, 0.5]"},
        RangeCase{"[materials.glass]\nyoungs_modulus = 0\n", "materials.glass.youngs_modulus", "0", "> 0"},
        RangeCase{"[materials.polyurethane]\ndensity = -1280\n", "materials.polyurethane.density", "-1280", "> 0"},
        RangeCase{"[contacts]\ngrain_grain = { restitution = 1.5, friction = 1.2 }\n",
                  "contacts.grain_grain.restitution", "1.5", "(0, 1]"},
        RangeCase{"[contacts]\ngrain_wall = { restitution = 0 }\n", "contacts.grain_wall.restitution", "0", "(0, 1]"},
        RangeCase{"[contacts]\ngrain_intruder = { friction = -0.1 }\n", "contacts.grain_intruder.friction", "-0.1",
                  ">= 0"},
        RangeCase{"[basal]\ngrain_dynamic = -0.4\n", "basal.grain_dynamic", "-0.4", ">= 0"},
        RangeCase{"[basal]\ngrain_static = -1\n", "basal.grain_static", "-1", ">= 0"},
        RangeCase{"[basal]\nintruder_dynamic = -1\n", "basal.intruder_dynamic", "-1", ">= 0"},
        RangeCase{"[basal]\nscale = -0.5\n", "basal.scale", "-0.5", ">= 0"},
        RangeCase{"[basal]\ngravity = 0\n", "basal.gravity", "0", "> 0"},
        RangeCase{"[basal]\nthreshold_speed = 0\n", "basal.threshold_speed", "0", "> 0"},
        RangeCase{"[basal]\nrule = \"static\"\n", "basal.rule", "\"static\"", "one of \"coulomb\", \"stop\", \"creep\""},
        RangeCase{"[basal]\ncreep_time = 0\n", "basal.creep_time", "0", "> 0"},
        RangeCase{"[speed]\nsleep_creep_speed = -1e-6\n", "speed.sleep_creep_speed", "-1e-6", ">= 0"},
        RangeCase{"[run]\ndt = 0\n", "run.dt", "0", "\"auto\""},
        RangeCase{"[run]\ndt = \"fast\"\n", "run.dt", "\"fast\"", "\"auto\""},
        RangeCase{"[run]\ndt = nan\n", "run.dt", "nan", "> 0"},
        RangeCase{"[run]\nduration = \"forever\"\n", "run.duration", "\"forever\"", "\"travel\""},
        RangeCase{"[run]\nduration = -1.0\n", "run.duration", "-1.0", "> 0"},
        RangeCase{"[run]\ndt_safety = 1.5\n", "run.dt_safety", "1.5", "(0, 1]"},
        RangeCase{"[run]\nrelax_time = -1\n", "run.relax_time", "-1", ">= 0"},
        RangeCase{"[run]\nthreads = -2\n", "run.threads", "-2", ">= 0"},
        RangeCase{"[run]\nframe_interval = 0\n", "run.frame_interval", "0", "> 0"},
        RangeCase{"[run]\ndrag_interval = -0.001\n", "run.drag_interval", "-0.001", "> 0"},
        RangeCase{"[run]\nskin = 0\n", "run.skin", "0", "> 0"},
        RangeCase{"[run]\nmax_overlap = 1.0\n", "run.max_overlap", "1.0", "(0, 1)"},
        RangeCase{"[cell]\nwidth = inf\n", "cell.width", "inf", "finite"}));

TEST(SceneLoaderErrors, RangeErrorGivesTheLineAndColumnOfTheValue) {
  expect_error("# comment\n[contacts]\ngrain_grain = { restitution = 1.5, friction = 1.2 }\n",
               {"bad.toml:3:31:", "contacts.grain_grain.restitution"});
}

TEST(SceneLoaderErrors, ShrinkingTheCellAroundTheDefaultIntruderPathIsCaught) {
  // The offending intruder.start was not written: the message says it is the default.
  expect_error("[cell]\nwidth = 0.1\n", {"intruder.start", "[-0.16, 0.0] (default)", "|x| < 0.042"});
  // With the intruder disabled its path does not need to fit.
  EXPECT_NO_THROW((void)load_scene_string("[cell]\nwidth = 0.1\n[intruder]\nenabled = false\n", "ok.toml"));
}

TEST(SceneLoaderErrors, MaterialsMustBeDefined) {
  expect_error("[grains]\nmaterial = \"rubber\"\n", {"grains.material", "\"rubber\"", "not a defined material",
                                                       "glass, polyurethane, steel"});
  expect_error("[intruder]\nmaterial = \"brass\"\n", {"intruder.material", "\"brass\"", "not a defined material"});
  expect_error("[walls]\nmaterial = \"acrylic\"\n", {"walls.material", "\"acrylic\"", "not a defined material"});
  // A new material needs all three fields.
  expect_error("[materials.rubber]\ndensity = 1100\n",
               {"materials.rubber", "density = 1100", "missing: youngs_modulus, poisson_ratio"});
  expect_error("materials = 3\n", {"`materials`", "3", "table"});
}

TEST(SceneLoader, NewMaterialsCanBeDefinedAndBuiltinsPartlyOverridden) {
  const Scene s = load_scene_string(
      "[materials.rubber]\nyoungs_modulus = 1e6\npoisson_ratio = 0.49\ndensity = 1100\n"
      "[materials.steel]\ndensity = 8000\n"
      "[grains]\nmaterial = \"rubber\"\n",
      "mat.toml");
  EXPECT_EQ(s.grains.material, "rubber");
  EXPECT_EQ(s.material("rubber").youngs_modulus, 1e6);
  EXPECT_EQ(s.material("rubber").poisson_ratio, 0.49);
  EXPECT_EQ(s.material("rubber").density, 1100);
  EXPECT_EQ(s.material("steel").density, 8000);
  EXPECT_EQ(s.material("steel").youngs_modulus, 1.96e9);  // untouched fields keep the default
  EXPECT_EQ(s.material("steel").poisson_ratio, 0.29);
}

TEST(SceneLoaderErrors, SyntaxErrorGivesFileLineAndColumn) {
  expect_error("[cell]\nwidth = 0.4\nheight = = 0.4\n", {"bad.toml:3:", "syntax"});
  expect_error("[cell]\nwidth = 0.4\n[cell]\n", {"bad.toml:3:", "syntax"});
  expect_error("[cell\n", {"bad.toml:1:", "syntax"});
}

TEST(SceneLoaderErrors, GrainFileMustExist) {
  expect_error("[grains]\nfile = \"no_such_grains.csv\"\n", {"grains.file", "\"no_such_grains.csv\"", "no such file"});
  // A folder is named as one (the scene text's folder is the working folder: "." is one).
  expect_error("[grains]\nfile = \".\"\n", {"grains.file", "is a folder, not a grain file"});
}

TEST(SceneOverrides, AnIntegerTooLargeForTomlIsOutOfRangeNotAString) {
  expect_error("", {"grains.seed", "99999999999999999999 is out of range", "9223372036854775807"},
               {"grains.seed=99999999999999999999"});
  expect_error("", {"grains.seed", "wrong type", "got a string"}, {"grains.seed=seven"});
}

// --- overrides ---------------------------------------------------------------------------

TEST(SceneOverrides, TakeEffectOnTopOfTheFile) {
  const Scene s = load_scene_string("[basal]\nscale = 0.5\n[contacts]\ngrain_grain = { restitution = 0.4 }\n",
                                    "file.toml", {},
                                    {"basal.scale=0.1", "run.dt=auto", "run.duration=12.5", "intruder.start=[-0.1,0]",
                                     "grains.material=steel", "grains.diameters = [0.003, 0.006]",
                                     "contacts.grain_grain.friction=0.5", "output.events=false", "grains.seed=42",
                                     "run.threads=3", "intruder.speed=1e-3", "intruder.speed=2e-3"});
  EXPECT_EQ(s.basal.scale, 0.1);  // the override wins over the file
  EXPECT_FALSE(s.run.dt.has_value());
  ASSERT_TRUE(s.run.duration.has_value());
  EXPECT_EQ(*s.run.duration, 12.5);
  EXPECT_EQ(s.intruder.start, Eigen::Vector2d(-0.1, 0.0));
  EXPECT_EQ(s.grains.material, "steel");  // a bare word is a string
  EXPECT_EQ(s.grains.diameters, (std::array<double, 2>{0.003, 0.006}));
  EXPECT_EQ(s.contacts.grain_grain.restitution, 0.4);  // the file's sibling key stays
  EXPECT_EQ(s.contacts.grain_grain.friction, 0.5);
  EXPECT_FALSE(s.output.events);
  EXPECT_EQ(s.grains.seed, 42u);
  EXPECT_EQ(s.run.threads, 3);
  EXPECT_EQ(s.intruder.speed, 2e-3);  // the later override wins
}

TEST(SceneOverrides, CanDefineAMaterialAndSetTravel) {
  const Scene s = load_scene_string("[run]\nduration = 3.0\n", "file.toml", {},
                                    {"materials.rubber.youngs_modulus=1e6", "materials.rubber.poisson_ratio=0.49",
                                     "materials.rubber.density=1100", "walls.material=rubber", "run.duration=travel"});
  EXPECT_EQ(s.walls.material, "rubber");
  EXPECT_EQ(s.material("rubber").density, 1100);
  EXPECT_FALSE(s.run.duration.has_value());
}

TEST(SceneOverrides, AreValidatedAndTheMessageSaysTheyCameFromSet) {
  expect_error("", {"--set basal.scale=-1", "basal.scale", "-1", ">= 0"}, {"basal.scale=-1"});
  expect_error("", {"--set basal.scael=0.1", "basal.scael", "did you mean `basal.scale`?"}, {"basal.scael=0.1"});
  expect_error("", {"--set run.dt=fast", "run.dt", "\"fast\"", "\"auto\""}, {"run.dt=fast"});
  expect_error("", {"--set cell.width=wide", "cell.width", "\"wide\"", "a number"}, {"cell.width=wide"});
  expect_error("", {"--set grains.material=rubber", "grains.material", "\"rubber\"", "not a defined material"},
               {"grains.material=rubber"});
  expect_error("", {"--set materials.rubber.density=3", "materials.rubber", "missing"}, {"materials.rubber.density=3"});
  expect_error("", {"--set intruder.start=[-0.3,0]", "intruder.start", "[-0.3, 0]", "outside"},
               {"intruder.start=[-0.3,0]"});
  // A file error is still located in the file when an override touches another key.
  expect_error("[cell]\nwidth = -1\n", {"bad.toml:2:", "cell.width"}, {"basal.scale=0.1"});
}

TEST(SceneOverrides, MalformedOverridesAreInputErrors) {
  expect_error("", {"--set basal.scale", "KEY=VALUE"}, {"basal.scale"});
  expect_error("", {"--set =0.1", "empty"}, {"=0.1"});
  expect_error("", {"--set basal..scale=0.1", "empty part"}, {"basal..scale=0.1"});
  expect_error("", {"--set cell.width.x=1", "cell.width", "not a table"}, {"cell.width=1", "cell.width.x=1"});
}

// --- round trip --------------------------------------------------------------------------

TEST(SceneToToml, DefaultSceneRoundTripsAndPrintsEveryKey) {
  const Scene original;
  const std::string text = scene_to_toml(original);
  expect_same_scene(load_scene_string(text, "printed.toml"), original);
  for (const char* part :
       {"[cell]", "[grains]", "[intruder]", "[walls]", "[materials.polyurethane]", "[materials.steel]",
        "[materials.glass]", "[contacts]", "[basal]", "[run]", "[output]", "duration = \"travel\"", "dt = 3.2e-6",
        "scale = 1.0", "file = \"\"", "dt_safety = 0.1", "skin = ", "max_overlap = 0.2", "youngs_modulus = 6.4e10"})
    EXPECT_NE(text.find(part), std::string::npos) << part << " not in:\n" << text;
  // The order of sections of docs/scene.md, section 2.
  EXPECT_LT(text.find("[cell]"), text.find("[grains]"));
  EXPECT_LT(text.find("[grains]"), text.find("[intruder]"));
  EXPECT_LT(text.find("[walls]"), text.find("[materials.polyurethane]"));
  EXPECT_LT(text.find("[contacts]"), text.find("[basal]"));
  EXPECT_LT(text.find("[run]"), text.find("[output]"));
}

TEST(SceneToToml, NonDefaultSceneRoundTripsExactly) {
  Scene s;
  s.cell.width = 0.3;
  s.cell.height = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  s.grains.packing_fraction = 0.8;
  s.grains.diameters = {1.0 / 300.0, 0.006};
  s.grains.number_ratio = {2.0, 0.0};
  s.grains.thickness = 1e-7;
  s.grains.material = "rubber";
  s.grains.seed = 123456789012345ULL;
  s.grains.file = "";
  s.intruder.enabled = false;
  s.intruder.diameter = 0.02;
  s.intruder.thickness = 0.004;
  s.intruder.material = "brass alloy";  // a name that needs quotes as a TOML key
  s.intruder.start = {-0.1, 0.05};
  s.intruder.end = {0.12, -0.05};
  s.intruder.speed = 1e-4;
  s.walls.material = "steel";
  s.materials["rubber"] = {1.5e6, 0.499, 1100.5};
  s.materials["brass alloy"] = {1.0e11, 0.34, 8500};
  s.materials["glass"].density = 2400;
  s.contacts.grain_grain = {1.0, 0.0};
  s.contacts.grain_intruder = {0.55, 2.5};
  s.contacts.grain_wall = {0.123456789, 0.987654321};
  s.basal = {0.3, 0.6, 0.5, 1e-3, 9.80665, 0.0, BasalRule::kStop, 1e-6};
  s.speed.sleep_creep_speed = 2.5e-7;
  s.run.dt = std::nullopt;
  s.run.dt_safety = 0.05;
  s.run.duration = 12.5;
  s.run.relax_time = 0.0;
  s.run.threads = 7;
  s.run.frame_interval = 0.02;
  s.run.drag_interval = 2.5e-4;
  s.run.skin = 3e-4;
  s.run.max_overlap = 0.05;
  s.output = {false, true, false};
  const std::string text = scene_to_toml(s);
  EXPECT_NE(text.find("dt = \"auto\""), std::string::npos) << text;
  EXPECT_NE(text.find("duration = 12.5"), std::string::npos) << text;
  EXPECT_NE(text.find("[materials.rubber]"), std::string::npos) << text;
  EXPECT_NE(text.find("[materials.\"brass alloy\"]"), std::string::npos) << text;
  const Scene back = load_scene_string(text, "printed.toml");
  expect_same_scene(back, s);
  EXPECT_EQ(scene_to_toml(back), text);  // printing is a fixed point
}

TEST(SceneToToml, GrainFileIsPrintedAsGivenAndResolvedAgainstTheSceneFolder) {
  TempDir dir;
  dir.write("grains.csv", "x,y,r\n0,0,0.002\n");
  const auto path = dir.write("scene.toml", "[grains]\nfile = \"grains.csv\"\n");
  const Scene s = load_scene_file(path);
  EXPECT_EQ(s.grains.file, "grains.csv");
  EXPECT_EQ(fs::weakly_canonical(resolve_grain_file(s)), fs::weakly_canonical(dir.path() / "grains.csv"));
  const std::string text = scene_to_toml(s);
  EXPECT_NE(text.find("file = \"grains.csv\""), std::string::npos) << text;
  const Scene back = load_scene_string(text, "printed.toml", s.base_dir);
  expect_same_scene(back, s);
  // A string without base_dir resolves nothing: the relative name is not found here.
  EXPECT_THROW((void)load_scene_string(text, "printed.toml"), InputError);
  EXPECT_TRUE(resolve_grain_file(Scene{}).empty());
}

// --- the shipped scene files -------------------------------------------------------------

// The scene with the one swept key put back to its default must print as the default scene:
// a sweep file changes exactly the key in its name.
void expect_only_key_changed(Scene s, const std::string& file) {
  const Scene reference;
  s.intruder.speed = reference.intruder.speed;
  s.grains.packing_fraction = reference.grains.packing_fraction;
  s.basal.scale = reference.basal.scale;
  s.base_dir.clear();
  EXPECT_EQ(scene_to_toml(s), scene_to_toml(reference)) << file << " changes more than its swept key";
}

TEST(SceneFiles, EveryShippedSceneValidatesAndSweepsSetTheValueInTheirName) {
  const fs::path root = fs::path(CHAINSCOPE_SOURCE_DIR) / "data" / "scenes";
  const std::regex speed(R"(v0_([0-9.]+)mm\.toml)"), phi(R"(phi_([0-9.]+)\.toml)"), scale(R"(scale_([0-9.]+)\.toml)");
  std::map<std::string, std::vector<double>> seen;
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".toml") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    const std::string folder = entry.path().parent_path().filename().string();
    SCOPED_TRACE(entry.path().string());
    Scene s;
    ASSERT_NO_THROW(s = load_scene_file(entry.path()));
    // Every shipped scene says which basal rule it uses (docs/validation.md, section 1).
    EXPECT_TRUE(toml::parse_file(entry.path().string())["basal"]["rule"].is_string()) << name << " names no basal.rule";
    std::smatch m;
    if (folder == "sweep_speed") {
      ASSERT_TRUE(std::regex_match(name, m, speed)) << name;
      const double v0 = std::stod(m[1]) * 1e-3;
      EXPECT_NEAR(s.intruder.speed, v0, 1e-12 * v0);
      seen[folder].push_back(std::stod(m[1]));
      expect_only_key_changed(s, name);
    } else if (folder == "sweep_phi") {
      ASSERT_TRUE(std::regex_match(name, m, phi)) << name;
      EXPECT_DOUBLE_EQ(s.grains.packing_fraction, std::stod(m[1]));
      seen[folder].push_back(std::stod(m[1]));
      expect_only_key_changed(s, name);
    } else if (folder == "sweep_basal") {
      ASSERT_TRUE(std::regex_match(name, m, scale)) << name;
      EXPECT_DOUBLE_EQ(s.basal.scale, std::stod(m[1]));
      seen[folder].push_back(std::stod(m[1]));
      expect_only_key_changed(s, name);
    } else if (name == "base_case.toml") {
      s.base_dir.clear();
      expect_same_scene(s, Scene{});  // the base case is the defaults
    }
  }
  EXPECT_GE(files, 21);
  for (auto& [folder, values] : seen) std::sort(values.begin(), values.end());
  EXPECT_EQ(seen["sweep_speed"], (std::vector<double>{0.1, 0.2, 0.5, 1, 2.7, 5, 10}));
  EXPECT_EQ(seen["sweep_phi"], (std::vector<double>{0.76, 0.78, 0.80, 0.82, 0.83}));
  EXPECT_EQ(seen["sweep_basal"], (std::vector<double>{0.001, 0.01, 0.1, 0.25, 0.5, 0.75, 1}));
}

}  // namespace
}  // namespace chainscope::sim
