// `chainscope bench` (docs/performance.md, section 3; docs/cli.md, section 9): one fixed
// benchmark scene run as a reference with every skip off at the study's dt, then variants
// (each skip on, all skips on, thread counts, dt x2, x3, x6 and "auto"). Every run starts
// from the same relaxed packing, writes a real run file and feeds the in-situ analyses
// (fabric, drag, chains); the suite reports wall time, ns per grain-step, awake fraction,
// rebuilds and the errors of <F_D>, <Z>, <rho> (ROI, all contacts), <L>/d_g and the chain
// breaks against the reference, also in units of the reference's standard error.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace chainscope::apps {

// A time-averaged observable and its standard error (block averaging; for a count, sqrt(n)).
struct Measured {
  double value = 0.0;
  double stderr_ = 0.0;
};

struct BenchVariant {
  std::string name;
  std::vector<std::string> overrides;  // --set KEY=VALUE on top of the bench scene
  int threads = 1;
  // Moves the first grain by this much (m) before the run: a reference run that differs
  // only at round-off level shows how far chaos alone carries the averages (the floor
  // against which every other error must be read).
  double perturbation = 0.0;
  // grains.seed of the packing the run starts from (0: the bench scene's own). Runs with
  // the same seed start from the same relaxed packing.
  std::uint64_t seed = 0;
};

struct BenchResult {
  BenchVariant variant;
  double dt = 0.0;                 // s
  std::size_t grains = 0;
  std::int64_t steps = 0;
  double wall_seconds = 0.0;       // stepping, with the run file and the in-situ analyses
  double ns_per_grain_step = 0.0;
  double awake_fraction = 1.0;
  std::int64_t rebuilds = 0;
  Measured drag, z, rho, length;   // N, -, -, L / d_g
  Measured breaks;                 // broken chains
};

struct BenchPlan {
  std::string scene_toml;          // the bench scene (base physics in a small cell)
  std::vector<BenchVariant> variants;  // the first is the reference
};

// The full plan (about 12 minutes here) or the quick one (about 3 minutes).
BenchPlan bench_plan(bool quick);
// The ensemble plan: the reference and the default skips, each from `seeds` packings
// (grains.seed = first_seed ... first_seed + seeds - 1), in pairs: reference and skips of
// one seed start from the same packing. A single run of this chaotic scene cannot resolve
// a 2 % change of <F_D> (one grain moved by 0.1 nm changes it by more); an ensemble of
// paired runs can. Disjoint seed ranges can run at once (one core each) and be combined
// (bench/combine_ensembles.py).
BenchPlan bench_ensemble_plan(bool quick, int seeds, int first_seed = 1);

// Mean of paired samples and of their differences, each with its standard error (the
// spread over the pairs / sqrt(pairs)).
struct PairedComparison {
  std::size_t pairs = 0;
  Measured reference, variant, difference;
};
PairedComparison compare_paired(const std::vector<double>& reference, const std::vector<double>& variant);

// Runs every variant in `work_dir` (created; run files and reports go there). `on_result`
// is called after each run.
std::vector<BenchResult> run_bench(const BenchPlan& plan, const std::filesystem::path& work_dir,
                                   const std::function<void(const BenchResult&)>& on_result);

}  // namespace chainscope::apps
