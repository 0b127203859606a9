// The scene schema (sim/scene/scene_schema.hpp): every table and key of the scene file. The
// defaults are the reference case (docs/scene.md, section 3). `help`, `note` and `more` make
// the meaning column of the docs' key table (Markdown: backquotes mark names); `comment` is
// the short TOML comment of `chainscope scene`.
#include "sim/scene/scene_schema.hpp"

#include <algorithm>

#include "sim/scene/scene_checks.hpp"

namespace chainscope::sim {
namespace {

#define KEY CHAINSCOPE_SCENE_FIELD
using NumberPair = Pair<std::array<double, 2>>;
using Point = Pair<Eigen::Vector2d>;

// Random close packing of the bidisperse mixture (docs/scene.md, section 5): above it no
// packing exists.
constexpr double kMaxPackingFraction = 0.84;

constexpr PairRule kSmallFirst{"small <= large", [](double a, double b) { return a <= b; },
                               "the small diameter comes first, so it must be <= the large one"};
constexpr PairRule kNotBothZero{"not both 0", [](double a, double b) { return a > 0 || b > 0; },
                                "at least one must be > 0"};
constexpr CrossCheck kInsideCell{"the whole intruder inside the cell, when enabled", intruder_start_problem};
constexpr CrossCheck kMovesInsideCell{"!= start; the whole intruder inside the cell, when enabled",
                                      intruder_end_problem};
constexpr CrossCheck kExistingFile{"\"\" or an existing file", grain_file_problem};

}  // namespace

const std::vector<SceneTable>& scene_tables() {
  static const std::vector<SceneTable> tables{
      {"cell"},
      {"grains"},
      {"intruder"},
      {"walls"},
      {"materials"},
      {"materials.NAME"},
      {"contacts", "restitution in (0, 1], friction >= 0"},
      {"contacts.grain_grain"},
      {"contacts.grain_intruder"},
      {"contacts.grain_wall"},
      {"basal"},
      {"run"},
      {"speed", "the skips of docs/performance.md; each can be turned off for comparison"},
      {"output"},
  };
  return tables;
}

std::string_view table_comment(std::string_view name) {
  for (const auto& t : scene_tables())
    if (t.name == name) return t.comment;
  return {};
}

std::span<const BuiltinMaterial> builtin_materials() {
  static constexpr BuiltinMaterial materials[] = {
      {"polyurethane", {4.14e6, 0.5, 1280.0}},
      {"steel", {1.96e9, 0.29, 7800.0}},
      {"glass", {0.64e11, 0.23, 2500.0}},
  };
  return materials;
}

std::vector<std::string> material_names(const Scene& scene) {
  std::vector<std::string> names;
  for (const auto& b : builtin_materials())
    if (scene.materials.count(std::string(b.name))) names.emplace_back(b.name);
  for (const auto& [name, m] : scene.materials)
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  return names;
}

const std::vector<SceneKey>& scene_keys() {
  static const std::vector<SceneKey> keys{
      {.kind = Number{KEY(cell.width), 0.400, kPositive},
       .unit = "m",
       .help = "L_x, the cell's width; the cell is centred at the origin",
       .comment = "L_x, m; the cell is centred at the origin"},
      {.kind = Number{KEY(cell.height), 0.400, kPositive}, .unit = "m", .help = "L_y, the cell's height",
       .comment = "L_y"},

      {.kind = Number{KEY(grains.packing_fraction), 0.76, Bound{0, false, kMaxPackingFraction, true}},
       .help = "target phi of the generated packing",
       .note = "above about 0.84 (random close packing of the mixture) the grains cannot be packed",
       .more = "see section 5"},
      {.kind = NumberPair{KEY(grains.diameters), {0.004, 0.005}, "[small, large]", kPositive, kSmallFirst},
       .unit = "m",
       .help = "d_s, d_l: small and large grain diameters",
       .more = "their mean d_g = (d_s + d_l)/2 is the length unit of the analyses",
       .comment = "small, large"},
      {.kind = NumberPair{KEY(grains.number_ratio), {1.0, 0.64}, "[N_small, N_large]", kNonNegative, kNotBothZero},
       .help = "N_small : N_large",
       .comment = "N_small : N_large"},
      {.kind = Number{KEY(grains.thickness), 0.0032, kPositive},
       .unit = "m",
       .help = "h_g, the disks' thickness; a grain's mass is rho pi r^2 h_g"},
      {.kind = MaterialName{KEY(grains.material), "polyurethane"}, .help = "material of the grains"},
      {.kind = Integer<std::uint64_t>{KEY(grains.seed), 1}, .help = "seed of the packing generator"},
      {.kind = Text{KEY(grains.file), ""},
       .help = "grain file (CSV x,y,r[,vx,vy,omega] with a header line) instead of a packing, relative to the "
               "scene file's folder",
       .more = "no packing and no relaxation (section 4)",
       .comment = "CSV \"x,y,r[,vx,vy,omega]\" (header line), relative to the scene file; replaces packing",
       .check = kExistingFile},

      {.kind = Flag{KEY(intruder.enabled), true}, .help = "false: no intruder"},
      {.kind = Number{KEY(intruder.diameter), 0.016, kPositive}, .unit = "m", .help = "d_int"},
      {.kind = Number{KEY(intruder.thickness), 0.0036, kPositive},
       .unit = "m",
       .help = "h_int; its mass is rho pi r^2 h_int"},
      {.kind = MaterialName{KEY(intruder.material), "steel"}, .help = "material of the intruder"},
      {.kind = Point{KEY(intruder.start), {-0.160, 0.0}, "[x, y]"},
       .unit = "m",
       .help = "centre at time 0",
       .check = kInsideCell},
      {.kind = Point{KEY(intruder.end), {0.160, 0.0}, "[x, y]"},
       .unit = "m",
       .help = "centre where it stops",
       .check = kMovesInsideCell},
      {.kind = Number{KEY(intruder.speed), 0.0027, kPositive},
       .unit = "m/s",
       .help = "V0: the intruder's speed from start to end, or that of the spring's far end",
       .comment = "V0, m/s"},
      {.kind = Choice<IntruderDrive>{KEY(intruder.drive), IntruderDrive::kSpeed, kIntruderDriveNames},
       .help = "\"speed\": moved at V0 whatever resists; \"spring\": pulled by a spring whose far end moves at V0; "
               "\"force\": pushed by a constant force",
       .more = "`docs/physics.md`, section 1",
       .comment = "\"speed\" (V0), \"spring\" (far end at V0) or \"force\" (constant)"},
      {.kind = Number{KEY(intruder.spring_stiffness), 50.0, kPositive},
       .unit = "N/m",
       .help = "`intruder.drive` \"spring\": its stiffness k",
       .comment = "N/m, drive \"spring\""},
      {.kind = Number{KEY(intruder.force), 0.3, kPositive},
       .unit = "N",
       .help = "`intruder.drive` \"force\": the force along start -> end",
       .comment = "N, drive \"force\""},

      {.kind = MaterialName{KEY(walls.material), "glass"}, .help = "material of the four side walls"},

      {.kind = MaterialNumber{"materials.NAME.youngs_modulus", &Material::youngs_modulus, kPositive},
       .unit = "Pa",
       .help = "E, Young's modulus",
       .comment = "E, Pa"},
      {.kind = MaterialNumber{"materials.NAME.poisson_ratio", &Material::poisson_ratio, Bound{-1, false, 0.5, true}},
       .help = "nu, Poisson's ratio",
       .comment = "nu"},
      {.kind = MaterialNumber{"materials.NAME.density", &Material::density, kPositive},
       .unit = "kg/m^3",
       .help = "rho, density",
       .comment = "rho, kg/m^3"},

      {.kind = Number{KEY(contacts.grain_grain.restitution), 0.3, Bound{0, false, 1, true}},
       .help = "e of grain-grain contacts"},
      {.kind = Number{KEY(contacts.grain_grain.friction), 1.2, kNonNegative},
       .help = "Coulomb mu of grain-grain contacts"},
      {.kind = Number{KEY(contacts.grain_intruder.restitution), 0.7, Bound{0, false, 1, true}},
       .help = "e of grain-intruder contacts"},
      {.kind = Number{KEY(contacts.grain_intruder.friction), 1.8, kNonNegative},
       .help = "mu of grain-intruder contacts"},
      {.kind = Number{KEY(contacts.grain_wall.restitution), 0.7, Bound{0, false, 1, true}},
       .help = "e of grain-wall contacts"},
      {.kind = Number{KEY(contacts.grain_wall.friction), 0.4, kNonNegative}, .help = "mu of grain-wall contacts"},

      {.kind = Number{KEY(basal.grain_dynamic), 0.4, kNonNegative}, .help = "mu_d, grain-floor dynamic friction",
       .comment = "mu_d"},
      {.kind = Number{KEY(basal.grain_static), 0.7, kNonNegative}, .help = "mu_s, grain-floor static friction",
       .comment = "mu_s"},
      {.kind = Number{KEY(basal.intruder_dynamic), 0.7, kNonNegative},
       .help = "mu_iw, intruder-floor friction; reported in the run file, not part of F_D",
       .comment = "mu_iw (reported, not in F_D)"},
      {.kind = Number{KEY(basal.threshold_speed), 5e-4, kPositive},
       .unit = "m/s",
       .help = "v': below it the static rule applies",
       .comment = "v', m/s"},
      {.kind = Number{KEY(basal.gravity), 9.81, kPositive}, .unit = "m/s^2", .help = "g",
       .comment = "m/s^2"},
      {.kind = Number{KEY(basal.scale), 1.0, kNonNegative},
       .help = "multiplies mu_d, mu_s and mu_iw",
       .note = "0 turns basal friction off",
       .comment = "multiplies the three coefficients; 0 turns basal friction off"},
      {.kind = Choice<BasalRule>{KEY(basal.rule), BasalRule::kCreep, kBasalRuleNames},
       .help = "the rule below v' (`docs/physics.md`, sections 6.1-6.3; the default by measurement: `docs/validation.md`, "
               "section 1)",
       .more = "\"coulomb\" holds a grain while |F_c| <= mu_s m g; \"stop\" "
               "stops it on every step and applies -mu_s m g u/|u| (the study's words, time-step dependent); "
               "\"creep\" is \"stop\" with the mobility set by `basal.creep_time`",
       .comment = "below v': \"coulomb\" (held while |F_c| <= mu_s m g), \"stop\" (the study's words), \"creep\""},
      {.kind = Number{KEY(basal.creep_time), 3.2e-6, kPositive},
       .unit = "s",
       .help = "t_c of \"creep\": a grain below v' moves at (F_c + F_b) t_c / m",
       .comment = "s, \"creep\": a grain below v' moves at (F_c + F_b) creep_time / m"},
      {.kind = Choice<CreepCrossing>{KEY(basal.creep_crossing), CreepCrossing::kStep, kCreepCrossingNames},
       .help = "how \"creep\" finds a grain below v' (`docs/physics.md`, section 6.3)",
       .more = "\"step\" tests each step's half-step velocity and stops every grain below v', as \"stop\" does; "
               "\"path\" follows the velocity along the step and stops a grain only while its creep velocity stays "
               "at or below v', and starts a break-out at v' from the moment within the step the creep speed reached it",
       .comment = "\"creep\": \"step\" (as \"stop\") or \"path\" (along the step's velocity)"},

      {.kind = NumberOrWord{KEY(run.dt), 3.2e-6, "auto", "a safety factor times the smallest Rayleigh time"},
       .unit = "s",
       .help = "time step, or \"auto\": `run.dt_safety` times the smallest Rayleigh time of the grains, "
               "at most the step the dt ladder vouches for under the basal rule (`run.dt_rule_limit`)",
       .comment = "seconds, or \"auto\""},
      {.kind = Number{KEY(run.dt_safety), 0.1, Bound{0, false, 1, true}},
       .help = "factor of the Rayleigh time for dt = \"auto\"",
       .comment = "\"auto\": this factor times the smallest Rayleigh time"},
      {.kind = Flag{KEY(run.dt_rule_limit), true},
       .help = "dt = \"auto\" takes at most the largest step the dt ladder vouches for under basal.rule; false: "
               "the stability choice alone",
       .more = "`docs/physics.md`, section 7",
       .comment = "\"auto\": at most the step the dt ladder vouches for under the basal rule"},
      {.kind = NumberOrWord{KEY(run.duration), std::nullopt, "travel", "until the intruder reaches its end"},
       .unit = "s",
       .help = "simulated time after relaxation, or \"travel\": until the intruder reaches `end`",
       .more = "\"travel\" needs an intruder",
       .comment = "seconds after relaxation, or \"travel\": until the intruder reaches end"},
      {.kind = Number{KEY(run.relax_time), 1.0, kNonNegative},
       .unit = "s",
       .help = "generated packings only: longest relaxation with the intruder at rest",
       .more = "it stops earlier once every grain is at rest",
       .comment = "generated packings only: settle with the intruder at rest"},
      {.kind = Integer<int>{KEY(run.threads), 0},
       .help = "OpenMP threads; 0: OMP_NUM_THREADS if set, else every processor",
       .more = "results do not depend on it",
       .comment = "0: OMP_NUM_THREADS if set, else every processor"},
      {.kind = Number{KEY(run.frame_interval), 0.01, kPositive}, .unit = "s", .help = "time between stored frames",
       .comment = "seconds between stored frames"},
      {.kind = Number{KEY(run.drag_interval), 0.001, kPositive}, .unit = "s", .help = "time between drag samples",
       .comment = "seconds between drag samples"},
      {.kind = Number{KEY(run.skin), 0.0004, kPositive}, .unit = "m", .help = "Verlet skin of the neighbour list",
       .comment = "m, Verlet skin of the neighbour list"},
      {.kind = Number{KEY(run.max_overlap), 0.2, Bound{0, false, 1, false}},
       .help = "blow-up: an overlap above this stops the run",
       .note = "a fraction of the smaller radius",
       .comment = "stop the run above this overlap / smaller radius"},

      {.kind = Flag{KEY(speed.sleep), true},
       .help = "held, still grains with still neighbours are not integrated",
       .more = "`docs/performance.md`, section 1",
       .comment = "held, still grains with still neighbours are not integrated"},
      {.kind = Number{KEY(speed.sleep_speed), 5e-5, kNonNegative},
       .unit = "m/s",
       .help = "a held grain is still while its rim speed |omega| r and |torque| r delay / I stay at or below this",
       .note = "0 sleeps only grains exactly at rest",
       .comment = "m/s, rim speed |omega| r (and |torque| r delay / I) of a still grain"},
      {.kind = Number{KEY(speed.sleep_delay), 0.0005, kNonNegative},
       .unit = "s",
       .help = "a grain must stay still this long (and its touching neighbours be still) before it falls asleep",
       .comment = "s a grain stays still before it falls asleep"},
      {.kind = Number{KEY(speed.sleep_creep_speed), 0.0, kNonNegative},
       .unit = "m/s",
       .help = "`basal.rule` \"stop\" or \"creep\": a grain below v' is still while its mean creep speed "
               "|F_c| t_c / m stays at or below this",
       .note = "0 sleeps only grains without contact force",
       .comment = "m/s, \"stop\"/\"creep\": mean creep speed |F_c| creep_time / m of a still grain"},
      {.kind = Flag{KEY(speed.walk_all), true},
       .help = "while enough grains are awake and no sleeper touches anything, the step runs its loops over every "
               "grain, sleepers included (the same run, to the last bit); false: always over the awake lists",
       .more = "`docs/performance.md`, section 1.2",
       .comment = "a step with sleepers may walk every grain (the same run)"},
      {.kind = Flag{KEY(speed.skin_rebuild), true}, .help = "false: rebuild the neighbour list on every step",
       .comment = "false: rebuild the neighbour list every step"},
      {.kind = Flag{KEY(speed.frictionless_skip), true},
       .help = "false: do the tangential work of frictionless pairs anyway",
       .comment = "no tangential work for frictionless pairs"},
      {.kind = Flag{KEY(speed.basal_skip), true},
       .help = "false: evaluate the basal rule even when `basal.scale` = 0",
       .comment = "no basal work when basal.scale = 0"},
      {.kind = Flag{KEY(speed.frame_skip), true},
       .help = "false: record contact forces and build a frame on every step",
       .comment = "false: record forces and build a frame every step"},

      {.kind = Flag{KEY(output.frames), true}, .help = "store positions, velocities and angles of every frame"},
      {.kind = Flag{KEY(output.contacts), true}, .help = "store the contacts of every frame"},
      {.kind = Flag{KEY(output.events), true}, .help = "store contact made / broken events"},
      {.kind = Number{KEY(output.checkpoint_interval), 60.0, kNonNegative},
       .unit = "s",
       .help = "wall time between checkpoints in `RUN.h5.state`, from which `simulate --resume` continues a run",
       .note = "0: after every block of steps (every step with `speed.frame_skip` = false)",
       .more = "`docs/run_file.md`, section 6",
       .comment = "s of wall time between checkpoints (simulate --resume)"},
  };
  return keys;
}

#undef KEY

const SceneKey* find_scene_key(std::string_view name) {
  for (const auto& k : scene_keys())
    if (k.name() == name) return &k;
  return nullptr;
}

std::vector<std::string_view> table_children(std::string_view prefix) {
  std::vector<std::string_view> out;
  for (const auto& k : scene_keys()) {
    std::string_view rest = k.name();
    if (!prefix.empty()) {
      if (!(rest.starts_with(prefix) && rest.size() > prefix.size() && rest[prefix.size()] == '.')) continue;
      rest.remove_prefix(prefix.size() + 1);
    }
    const auto child = rest.substr(0, rest.find('.'));
    if (std::find(out.begin(), out.end(), child) == out.end()) out.push_back(child);
  }
  return out;
}

}  // namespace chainscope::sim
