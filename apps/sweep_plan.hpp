// A sweep file (docs/sweep.md): a base scene, keys set for every run, a [vary] table of
// keys with lists of values whose product is the cases, and a number of seeds. Its runs are
// cases x seeds, each in DIR/<case>/seed-<k>/ with its scene resolved and checked before
// anything runs.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/scene/scene.hpp"

namespace chainscope::apps {

struct SweepCase {
  std::string name;                    // folder name: key=value pairs joined by "__", or "base"
  std::vector<std::string> values;     // one per varied key, as TOML text
  std::vector<std::string> overrides;  // the [set] keys, then KEY=VALUE of each varied key
};

struct SweepRun {
  std::size_t case_index = 0;
  std::uint64_t seed = 1;              // grains.seed
  std::filesystem::path folder;        // <case>/seed-<k>, relative to the sweep's output folder
  std::vector<std::string> overrides;  // the case's, then grains.seed
  std::string scene_toml;              // the run's resolved scene (what its run file stores)
  double cost = 0.0;                   // estimated work: grains x steps
};

struct SweepPlan {
  std::filesystem::path file;               // the sweep file
  std::string scene_toml;                   // the base scene's text
  std::string scene_origin;                 // for messages
  std::filesystem::path scene_dir;          // resolves a relative grains.file
  std::vector<std::string> keys;            // the varied keys, sorted
  std::vector<SweepCase> cases;
  int seeds = 1;
  std::uint64_t first_seed = 1;
  int threads = 1;                          // OpenMP threads of each run
  std::vector<SweepRun> runs;               // case by case, seed by seed
};

// Reads and checks a sweep file: unknown keys of the sweep file, wrong types, empty lists
// and scenes that do not load are InputError naming the file, the key and the value.
SweepPlan load_sweep(const std::filesystem::path& file);

// Run indices by estimated cost, the longest first (ties: in plan order).
std::vector<std::size_t> longest_first(const SweepPlan& plan);

// The work of a run, to order runs by: grains (from the packing fraction, or the grain
// file's rows) x the steps of relaxation and run.
double estimated_run_cost(const sim::Scene& scene);

}  // namespace chainscope::apps
