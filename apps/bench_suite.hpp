// `chainscope bench` (docs/performance.md, section 3): run time against error. A bench scene
// is run, for each basal rule, as a reference with every skip off at the scene's dt, then as
// variants (each skip on, all skips on, thread counts, dt x2, x4 and "auto"). Every run
// starts from the same relaxed packing, writes a real run file and feeds the in-situ
// analyses (fabric, drag, chains); the suite reports wall time, ns per grain-step, awake
// fraction, rebuilds and the errors of <F_D>, <Z>, <rho> (ROI, all contacts), <L>/d_g and
// the chain breaks against each variant's baseline, also in its standard errors.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "apps/run_metrics.hpp"
#include "apps/work_queue.hpp"

namespace chainscope::apps {

struct BenchVariant {
  std::string kind;                    // "reference", "all skips", "all skips, dt x2", ...
  std::vector<std::string> overrides;  // --set KEY=VALUE on top of the bench scene
  int threads = 1;
  // Moves the first grain by this much (m) before the run: a reference run that differs
  // only at round-off level shows how far chaos alone carries the averages (the floor
  // against which every other error must be read).
  double perturbation = 0.0;
  // grains.seed of the packing the run starts from (0: the bench scene's own). Runs with
  // the same seed start from the same relaxed packing.
  std::uint64_t seed = 0;
  std::string rule;           // basal.rule of the run ("coulomb", "stop", "creep")
  // The kind of the run of the same rule and seed whose results this one's errors are read
  // against (its own kind for a baseline).
  std::string baseline_kind;
  bool is_baseline() const { return kind == baseline_kind; }
  // Whether `b` is the run this one's errors are read against: same rule and seed, its baseline kind.
  bool has_baseline(const BenchVariant& b) const { return b.rule == rule && b.seed == seed && b.kind == baseline_kind; }
  // Whether `b` is the same run of a plan: rule, kind and seed (a plan holds each once).
  bool is_run(const BenchVariant& b) const { return b.rule == rule && b.kind == kind && b.seed == seed; }
  std::string name() const;  // rule, kind and seed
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
  // Why the run stopped before its end (a blow-up: docs/cli.md, section 2), empty when it
  // finished; a failed run has no numbers (NaN).
  std::string failure;
  bool failed() const { return !failure.empty(); }
};

struct BenchPlan {
  std::string scene_toml;     // the bench scene (base physics in a small cell, or a user's scene)
  std::string scene_origin;   // where it came from, for messages
  std::filesystem::path scene_dir;  // resolves a relative grains.file of a user's scene
  std::vector<BenchVariant> variants;
};

// The bench scenes: the full one (100 mm cell) and the quick one (80 mm).
std::string bench_scene(bool quick);

// What an ensemble compares, per seed and rule: "skips" (every skip off against the default
// skips, at the scene's dt) or "dt" (the default skips at the scene's dt against dt x2, x4
// and "auto").
enum class BenchComparison { kSkips, kDt };

// The single-run plan for `rules` (the first rule also gets the perturbed reference, each
// skip alone and two threads; `quick` leaves those out). `dt` is the scene's time step (s).
BenchPlan bench_plan(bool quick, const std::vector<std::string>& rules, double dt);
// The ensemble plan: `comparison` for each rule from `seeds` packings (grains.seed =
// first_seed ... first_seed + seeds - 1), paired: the runs of one seed start from the same
// packing. A single run of this chaotic scene cannot resolve a 2 % change of <F_D> (one
// grain moved by 0.1 nm changes it by more); an ensemble of paired runs can. Under kDt,
// `rungs` names the larger time steps to run ("x2", "x4", "auto"; empty: all three).
BenchPlan bench_ensemble_plan(BenchComparison comparison, int seeds, int first_seed,
                              const std::vector<std::string>& rules, double dt,
                              const std::vector<std::string>& rungs = {});

// Mean of paired samples and of their differences, each with its standard error (the
// spread over the pairs / sqrt(pairs)).
struct PairedComparison {
  std::size_t pairs = 0;
  Measured reference, variant, difference;
};
PairedComparison compare_paired(const std::vector<double>& reference, const std::vector<double>& variant);

// One row of an ensemble summary: a variant kind of one rule against its baseline kind,
// paired by seed, for one observable. The bar: 2 % of the baseline's mean for <F_D>, 0.01
// for <Z> and <rho>, none for the rest. `within`: |difference| < bar and no run of the kind
// failed; `resolved`: the difference's standard error is below half the bar. A seed whose
// run or baseline failed is left out of the pairs; `failed` counts the kind's own failed runs.
struct EnsembleRow {
  std::string rule, kind, baseline_kind, observable;
  PairedComparison comparison;
  double bar = 0.0;  // NaN when none
  bool within = false, resolved = false;
  std::size_t failed = 0;
};
// Pairs every non-baseline result with its baseline of the same seed and rule. Throws
// InputError when a seed lacks its baseline or appears twice for one kind.
std::vector<EnsembleRow> summarise_ensemble(const std::vector<BenchResult>& results);

// The results of earlier ensembles from their run tables (bench's --seeds CSV), to combine
// disjoint seed ranges run at once. Throws InputError naming the file and the row.
std::vector<BenchResult> read_bench_table(const std::filesystem::path& path);
// The results of several run tables, one after the other.
std::vector<BenchResult> read_bench_tables(const std::vector<std::string>& paths);

// Whether two results of one run measured the same (grains, steps and every observable's
// value; the wall time of a run differs from one run of it to the next).
bool same_measurements(const BenchResult& a, const BenchResult& b);

// `results` with each run that appears more than once (the same rule, kind, seed and
// overrides, with the same measurements) kept once: tables written with --baselines repeat
// the baselines they took. Runs that differ are all kept, for summarise_ensemble to refuse.
std::vector<BenchResult> without_repeats(const std::vector<BenchResult>& results);

// Takes out of `plan` every baseline run that `earlier` (results read from earlier run
// tables) already holds, and returns those results in plan order: a rung added to an
// earlier ensemble then costs its own runs only (a failed run of a table is not taken). A
// run is deterministic, so the same scene, build, rule, seed, threads and overrides give
// the same numbers; a table does not record the scene or the build, so the caller vouches
// for those. Matching: rule, kind, seed, threads, overrides (in order) and dt (`dt`, the
// scene's, to 1e-12 relative). Throws
// InputError when two rows of `earlier` match one baseline with different numbers.
std::vector<BenchResult> take_earlier_baselines(BenchPlan& plan, const std::vector<BenchResult>& earlier, double dt);

// The plan as text (its scene, then one line per variant): an earlier attempt of the same
// bench wrote the same text in its work folder.
std::string plan_fingerprint(const BenchPlan& plan);

// Writes each seed's relaxed packing into `work_dir` (created), shared by the processes of
// `queue`; a packing an earlier attempt wrote is kept. run_bench calls it first.
void write_packings(const BenchPlan& plan, const std::filesystem::path& work_dir, WorkQueue& queue);
// The number of grains of a seed's packing that write_packings wrote.
std::size_t packing_grains(const std::filesystem::path& work_dir, std::uint64_t seed);

// Runs every variant in `work_dir` (created; run files and reports go there; under MPI a
// folder every rank sees), the longest first, shared by the processes of `queue`
// (apps/work_queue.hpp). A folder of an earlier attempt of the same plan is taken up where
// it ended: a run that finished (its run<i>/measured.txt) is not run again, one that was
// killed after a checkpoint is resumed from it (docs/run_file.md, section 6), any other
// runs from the start. Rank 0 gets the results in plan order, `on_result` called on each at
// the end; the other ranks get none.
std::vector<BenchResult> run_bench(const BenchPlan& plan, const std::filesystem::path& work_dir, WorkQueue& queue,
                                   const std::function<void(const BenchResult&)>& on_result);

// What a stopped attempt of the plan in `work_dir` has measured: the results of the runs that
// finished there (their run<i>/measured.txt) or failed (run<i>/failed.txt), in plan order,
// without those whose baseline has not finished; a baseline in `earlier`
// (take_earlier_baselines) counts as finished but is not returned. Runs nothing.
std::vector<BenchResult> finished_runs(const BenchPlan& plan, const std::filesystem::path& work_dir,
                                       const std::vector<BenchResult>& earlier = {});

}  // namespace chainscope::apps
