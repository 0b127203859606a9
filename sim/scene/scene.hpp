// The resolved scene (docs/scene.md): every key of the scene file, with the reference case
// (docs/scene.md, section 3) as its default. Described by the schema (scene_schema.hpp),
// loaded and validated by scene_loader.hpp; this struct is plain data that the simulator,
// the run file and the analyses read.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scene/material.hpp"

namespace chainscope::sim {

// The basal rule below the threshold speed v' (docs/physics.md, section 6): "coulomb"
// holds a grain while |F_c| <= mu_s m g; "stop" stops it on every step and applies
// -mu_s m g u/|u| (the study's words, time-step dependent); "creep" is "stop" with the
// mobility set by basal.creep_time instead of the time step.
enum class BasalRule { kCoulomb, kStop, kCreep };
inline constexpr std::array<std::string_view, 3> kBasalRuleNames{"coulomb", "stop", "creep"};  // in enum order
inline std::string_view basal_rule_name(BasalRule r) { return kBasalRuleNames[static_cast<std::size_t>(r)]; }

// How "creep" finds a grain below v' (docs/physics.md, section 6.3): "step" tests each step's
// half-step velocity and stops every grain found below v', as "stop" does; "path" follows the
// velocity along the step, stops a grain only while the creep velocity it would get stays
// at or below v', and times a break-out within the step: the time step no longer decides
// when a grain is stopped or breaks out.
enum class CreepCrossing { kStep, kPath };
inline constexpr std::array<std::string_view, 2> kCreepCrossingNames{"step", "path"};  // in enum order

// How the intruder is driven along its path (docs/physics.md, section 1): "speed" moves it at
// V0 whatever resists (kinematic); "spring" pulls it by a spring whose far end moves at V0;
// "force" pushes it with a constant force. Driven by a spring or a force it is a body of its
// own, guided along the line from start to end, against the grains and its floor friction.
enum class IntruderDrive { kSpeed, kSpring, kForce };
inline constexpr std::array<std::string_view, 3> kIntruderDriveNames{"speed", "spring", "force"};  // in enum order

// Restitution and friction of one kind of pair (grain-grain, grain-intruder, grain-wall).
struct PairContact {
  double restitution{};
  double friction{};
};

// Every member below is a key of the scene file of the same dotted name (`cell.width`,
// `contacts.grain_grain.restitution`, `materials.NAME.density`); its meaning, unit, default
// and allowed values are its row of the schema (sim/scene/scene_schema.cpp, docs/scene.md,
// section 2). The member initialisers only zero; Scene() sets the defaults.
struct Scene {
  Scene();

  struct Cell {
    double width{};
    double height{};
  } cell;

  struct Grains {
    double packing_fraction{};
    std::array<double, 2> diameters{};     // small, large
    std::array<double, 2> number_ratio{};  // N_small : N_large
    double thickness{};
    std::string material;
    std::uint64_t seed{};
    std::string file;  // as given; resolve_grain_file (sim/scene/scene_loader.hpp) gives the path to open
  } grains;

  struct Intruder {
    bool enabled{};
    double diameter{};
    double thickness{};
    std::string material;
    Eigen::Vector2d start{0.0, 0.0};
    Eigen::Vector2d end{0.0, 0.0};
    double speed{};
    IntruderDrive drive{};
    double spring_stiffness{};  // N/m
    double force{};             // N, along start -> end
  } intruder;

  struct Walls {
    std::string material;
  } walls;

  std::map<std::string, Material> materials;  // the built-in ones and the scene's [materials.NAME]

  struct Contacts {
    PairContact grain_grain;
    PairContact grain_intruder;
    PairContact grain_wall;
  } contacts;

  struct Basal {
    double grain_dynamic{};
    double grain_static{};
    double intruder_dynamic{};
    double threshold_speed{};
    double gravity{};
    double scale{};
    BasalRule rule{};
    double creep_time{};
    CreepCrossing creep_crossing{};
  } basal;

  struct Run {
    std::optional<double> dt;        // nullopt: "auto"
    double dt_safety{};
    bool dt_rule_limit{};            // "auto" at most the basal rule's vouched step
    std::optional<double> duration;  // nullopt: "travel"
    double relax_time{};
    int threads{};
    double frame_interval{};
    double drag_interval{};
    double skin{};
    double max_overlap{};
  } run;

  // The skips (docs/performance.md, section 1), each switchable off so `chainscope bench`
  // can measure it.
  struct Speed {
    bool sleep{};
    double sleep_speed{};
    double sleep_delay{};
    double sleep_creep_speed{};
    bool walk_all{};  // a step with sleepers may walk every grain (the same run)
    bool skin_rebuild{};
    bool frictionless_skip{};
    bool basal_skip{};
    bool frame_skip{};
  } speed;

  struct Output {
    bool frames{};
    bool contacts{};
    bool events{};
    double checkpoint_interval{};  // s of wall time between checkpoints (docs/run_file.md, section 6)
  } output;

  // Folder of the scene file (for grains.file); empty for the built-in demo or a string.
  std::filesystem::path base_dir;

  const Material& material(const std::string& name) const { return materials.at(name); }
  // Mean of the two grain diameters, d_g (docs/analyses.md, section 6), m.
  double mean_grain_diameter() const { return 0.5 * (grains.diameters[0] + grains.diameters[1]); }
};

}  // namespace chainscope::sim
