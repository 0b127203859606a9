// The resolved scene (docs/scene.md): every key of the scene file with the reference case
// (docs/scene.md, section 3) as its default. Loaded and validated by scene_loader.hpp; this
// struct is plain data that the simulator, the run file and the analyses read.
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

#include "sim/material.hpp"

namespace chainscope::sim {

// The basal rule below the threshold speed v' (docs/physics.md, section 6): "coulomb"
// holds a grain while |F_c| <= mu_s m g; "stop" stops it on every step and applies
// -mu_s m g u/|u| (the study's words, time-step dependent); "creep" is "stop" with the
// mobility set by basal.creep_time instead of the time step.
enum class BasalRule { kCoulomb, kStop, kCreep };
inline const std::vector<std::string_view> kBasalRuleNames{"coulomb", "stop", "creep"};  // in enum order
inline std::string_view basal_rule_name(BasalRule r) { return kBasalRuleNames[static_cast<std::size_t>(r)]; }

// Restitution and friction of one kind of pair (grain-grain, grain-intruder, grain-wall).
struct PairContact {
  double restitution = 0.3;  // e in (0, 1]
  double friction = 1.2;     // Coulomb mu >= 0
};

struct Scene {
  struct Cell {
    double width = 0.400;   // L_x, m; the cell is centred at the origin
    double height = 0.400;  // L_y, m
  } cell;

  struct Grains {
    double packing_fraction = 0.76;
    std::array<double, 2> diameters{0.004, 0.005};    // small, large; m
    std::array<double, 2> number_ratio{1.0, 0.64};    // N_small : N_large
    double thickness = 0.0032;                        // h_g, m
    std::string material = "polyurethane";
    std::uint64_t seed = 1;
    std::string file;  // CSV x,y,r[,vx,vy,omega]; relative to the scene file; replaces packing
  } grains;

  struct Intruder {
    bool enabled = true;
    double diameter = 0.016;   // m
    double thickness = 0.0036; // m
    std::string material = "steel";
    Eigen::Vector2d start{-0.160, 0.0};  // m
    Eigen::Vector2d end{0.160, 0.0};     // m
    double speed = 0.0027;               // V0, m/s
  } intruder;

  struct Walls {
    std::string material = "glass";
  } walls;

  std::map<std::string, Material> materials{
      {"polyurethane", {4.14e6, 0.5, 1280.0}},
      {"steel", {1.96e9, 0.29, 7800.0}},
      {"glass", {0.64e11, 0.23, 2500.0}},
  };

  struct Contacts {
    PairContact grain_grain{0.3, 1.2};
    PairContact grain_intruder{0.7, 1.8};
    PairContact grain_wall{0.7, 0.4};
  } contacts;

  struct Basal {
    double grain_dynamic = 0.4;     // mu_d
    double grain_static = 0.7;      // mu_s
    double intruder_dynamic = 0.7;  // mu_iw (reported, does not enter F_D)
    double threshold_speed = 5e-4;  // v', m/s
    double gravity = 9.81;          // g, m/s^2
    double scale = 1.0;             // multiplies the three coefficients; 0 turns basal friction off
    BasalRule rule = BasalRule::kCreep;  // the default by measurement (docs/validation.md, section 1)
    double creep_time = 3.2e-6;     // s, "creep": a grain below v' moves at (F_c + F_b) creep_time / m
  } basal;

  struct Run {
    std::optional<double> dt = 3.2e-6;  // s; nullopt means "auto"
    double dt_safety = 0.1;             // "auto": this factor times the smallest Rayleigh time
    std::optional<double> duration;     // s after relaxation; nullopt means "travel"
    double relax_time = 1.0;            // s, generated packings only (upper bound: stops once all grains are at rest)
    int threads = 0;                    // 0: all cores
    double frame_interval = 0.01;       // s between stored frames
    double drag_interval = 0.001;       // s between drag samples
    double skin = 0.0004;               // m, Verlet skin of the neighbour list
    double max_overlap = 0.2;           // blow-up: overlap above this fraction of the smaller radius stops the run
  } run;

  // The skips (docs/performance.md, section 1), each switchable off so `chainscope bench`
  // can measure it.
  struct Speed {
    bool sleep = true;            // held, still grains with still neighbours are not integrated
    double sleep_speed = 5e-5;      // m/s: a held grain is still while |omega| r and |torque| r delay / I stay at or below this
    double sleep_delay = 0.0005;   // s: still this long (and its touching neighbours still) before it falls asleep
    // m/s, basal.rule "stop" or "creep": a grain below v' is still while its mean creep
    // speed |F_c| creep_time / m stays at or below this (0: only grains without contact force)
    double sleep_creep_speed = 0.0;
    bool skin_rebuild = true;     // false: rebuild the neighbour list on every step
    bool frictionless_skip = true;  // false: do the tangential work of frictionless pairs anyway
    bool basal_skip = true;       // false: evaluate the basal rule even when basal.scale = 0
    bool frame_skip = true;       // false: record contact forces and build a frame on every step
  } speed;

  struct Output {
    bool frames = true;
    bool contacts = true;
    bool events = true;
  } output;

  // Folder of the scene file (for grains.file); empty for the built-in demo or a string.
  std::filesystem::path base_dir;

  const Material& material(const std::string& name) const { return materials.at(name); }
  // Mean of the two grain diameters, d_g (docs/analyses.md, section 6), m.
  double mean_grain_diameter() const { return 0.5 * (grains.diameters[0] + grains.diameters[1]); }
};

}  // namespace chainscope::sim
