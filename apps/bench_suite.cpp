#include "apps/bench_suite.hpp"

#include <fmt/core.h>

#include <cmath>
#include <map>

#include "apps/chains_report.hpp"
#include "apps/csv_table.hpp"
#include "apps/report_drag.hpp"
#include "apps/report_fabric.hpp"
#include "apps/run_writer_options.hpp"
#include "graph/block_average.hpp"
#include "sim/errors.hpp"
#include "sim/run_writer.hpp"
#include "sim/scene_loader.hpp"
#include "sim/simulation.hpp"

namespace chainscope::apps {

namespace {

// The base case's physics (every key at its reference value) in a smaller cell, the
// intruder at the study's V0 = 2.7 mm/s crossing the region of interest.
constexpr const char* kBenchScene = R"(
[cell]
width = 0.100
height = 0.100
[intruder]
start = [-0.015, 0.0]
end = [0.0, 0.0]
)";
constexpr const char* kQuickScene = R"(
[cell]
width = 0.060
height = 0.060
[intruder]
start = [-0.020, 0.0]
end = [-0.004, 0.0]
)";

// All skips off: the reference integrates every grain, rebuilds every step and builds a
// frame every step.
const std::vector<std::string> kAllOff{"speed.sleep=false", "speed.skin_rebuild=false", "speed.frictionless_skip=false",
                                       "speed.basal_skip=false", "speed.frame_skip=false"};

std::vector<std::string> with(std::vector<std::string> base, std::initializer_list<std::string> more) {
  base.insert(base.end(), more);
  return base;
}

std::vector<std::string> all_off_but(const std::string& key) {
  std::vector<std::string> out;
  for (const auto& s : kAllOff)
    if (s.rfind(key + "=", 0) != 0) out.push_back(s);
  return out;
}

}  // namespace

BenchPlan bench_plan(bool quick) {
  BenchPlan plan;
  plan.scene_toml = quick ? kQuickScene : kBenchScene;
  auto& v = plan.variants;
  v.push_back({"reference", kAllOff, 1});
  if (!quick) {
    v.push_back({"reference, x0 + 1e-10 m", kAllOff, 1, 1e-10});
    // frictionless_skip and basal_skip do nothing in the base physics (friction > 0, basal
    // friction on); their exactness is shown by the tests (Skips.*), so they are not run.
    for (const char* key : {"sleep", "skin_rebuild", "frame_skip"})
      v.push_back({fmt::format("only {}", key), all_off_but(fmt::format("speed.{}", key)), 1});
  }
  v.push_back({"all skips", {}, 1});
  v.push_back({"all skips", {}, 2});
  for (const char* f : {"2", "3", "6"})
    v.push_back({fmt::format("all skips, dt x{}", f), {fmt::format("run.dt={:.6g}", 3.2e-6 * std::stod(f))}, 1});
  v.push_back({"all skips, dt auto", {"run.dt=auto"}, 1});
  return plan;
}

BenchPlan bench_ensemble_plan(bool quick, int seeds, int first_seed) {
  if (seeds < 2) throw sim::InputError(fmt::format("--seeds {}: an ensemble needs at least 2 seeds", seeds));
  if (first_seed < 1) throw sim::InputError(fmt::format("--first-seed {}: seeds start at 1", first_seed));
  BenchPlan plan;
  plan.scene_toml = quick ? kQuickScene : kBenchScene;
  for (int s = first_seed; s < first_seed + seeds; ++s) {
    const auto seed = static_cast<std::uint64_t>(s);
    plan.variants.push_back({fmt::format("reference, seed {}", s), kAllOff, 1, 0.0, seed});
    plan.variants.push_back({fmt::format("all skips, seed {}", s), {}, 1, 0.0, seed});
  }
  return plan;
}

namespace {

Measured mean_and_stderr(const std::vector<double>& v) {
  const auto n = static_cast<double>(v.size());
  double mean = 0.0;
  for (const double x : v) mean += x;
  mean /= n;
  double var = 0.0;
  for (const double x : v) var += (x - mean) * (x - mean);
  // Sample variance (n - 1): the spread of independent samples.
  return {mean, v.size() > 1 ? std::sqrt(var / (n - 1.0) / n) : std::nan("")};
}

}  // namespace

PairedComparison compare_paired(const std::vector<double>& reference, const std::vector<double>& variant) {
  if (reference.size() != variant.size() || reference.empty())
    throw sim::InputError(fmt::format("paired comparison: {} reference and {} variant samples (need equal, > 0)",
                                      reference.size(), variant.size()));
  std::vector<double> d(reference.size());
  for (std::size_t k = 0; k < d.size(); ++k) d[k] = variant[k] - reference[k];
  return {reference.size(), mean_and_stderr(reference), mean_and_stderr(variant), mean_and_stderr(d)};
}

std::vector<BenchResult> run_bench(const BenchPlan& plan, const std::filesystem::path& work_dir,
                                   const std::function<void(const BenchResult&)>& on_result) {
  std::filesystem::create_directories(work_dir);
  // One relaxed packing per seed: pack and relax once with the reference settings, then
  // start every variant of that seed from the same grain file (positions at rest).
  std::map<std::uint64_t, std::filesystem::path> packings;
  const auto packing = [&](std::uint64_t seed) {
    const auto found = packings.find(seed);
    if (found != packings.end()) return found->second;
    const std::filesystem::path csv =
        work_dir / (seed == 0 ? std::string("bench_grains.csv") : fmt::format("bench_grains_seed{}.csv", seed));
    std::vector<std::string> sets;
    if (seed != 0) sets.push_back(fmt::format("grains.seed={}", seed));
    const sim::Scene scene = sim::load_scene_string(plan.scene_toml, "bench scene", {}, sets);
    sim::Simulation s(scene, sim::scene_to_toml(scene), 1);
    s.prepare();
    const auto& g = s.world().grains();
    std::vector<sim::GrainInit> out;
    for (std::size_t k = 0; k < g.size(); ++k) out.push_back({g.x[k], g.y[k], g.radius[k], 0.0, 0.0, 0.0});
    sim::write_grain_file(csv, out);
    packings[seed] = csv;
    return csv;
  };
  std::vector<BenchResult> results;
  for (std::size_t i = 0; i < plan.variants.size(); ++i) {
    const BenchVariant& v = plan.variants[i];
    const std::filesystem::path grains_csv = packing(v.seed);
    std::filesystem::path grains = grains_csv;
    if (v.perturbation != 0.0) {
      auto g = sim::read_grain_file(grains_csv);
      g.front().x += v.perturbation;
      grains = work_dir / fmt::format("bench_grains_{:02}.csv", i);
      sim::write_grain_file(grains, g);
    }
    auto overrides = with(v.overrides, {"grains.file=" + grains.string()});
    const sim::Scene scene = sim::load_scene_string(plan.scene_toml, "bench scene", {}, overrides);
    const std::filesystem::path dir = work_dir / fmt::format("run{:02}", i);
    std::filesystem::create_directories(dir);
    sim::Simulation sim(scene, sim::scene_to_toml(scene), v.threads);
    sim.prepare();
    FabricOptions fo;
    fo.print_table = false;
    fo.figures = false;
    DragOptions dro;
    dro.print_table = false;
    dro.figures = false;
    ChainReportOptions co;
    co.figures = false;
    co.print_summary = false;
    FabricReport fabric(fo, dir);
    DragReport drag(dro, dir);
    ChainReport chains(co, dir);
    sim::RunWriter writer(dir / "run.h5", run_writer_options(scene));
    sim::EventBus bus;
    for (sim::EventSink* s : std::initializer_list<sim::EventSink*>{&writer, &fabric, &drag, &chains}) bus.subscribe(*s);
    const sim::RunSummary sum = sim.run(bus);

    BenchResult r;
    r.variant = v;
    r.dt = sim.info().dt;
    r.grains = sum.grains;
    r.steps = sum.steps;
    r.wall_seconds = sum.wall_seconds;
    r.ns_per_grain_step = sum.ns_per_grain_step;
    r.awake_fraction = sum.awake_fraction;
    r.rebuilds = sum.neighbour_builds;
    const CsvTable ds = CsvTable::read(dir / "drag" / "drag_summary.csv");
    if (ds.rows() > 0) r.drag = {ds.number(0, "mean"), ds.number(0, "stderr")};
    double w0 = 0.0, w1 = 0.0;
    const CsvTable fsum = CsvTable::read(dir / "fabric" / "fabric_summary.csv");
    for (std::size_t k = 0; k < fsum.rows(); ++k) {
      if (fsum.text(k, "network") != "all" || fsum.text(k, "region") != "roi") continue;
      r.z = {fsum.number(k, "z_mean"), fsum.number(k, "z_stderr")};
      r.rho = {fsum.number(k, "rho_mean"), fsum.number(k, "rho_stderr")};
      w0 = fsum.number(k, "window_start");
      w1 = fsum.number(k, "window_end");
    }
    std::vector<double> length;
    const CsvTable cl = CsvTable::read(dir / "fabric" / "chain_length.csv");
    for (std::size_t k = 0; k < cl.rows(); ++k) {
      const double t = cl.number(k, "time");
      if (t >= w0 && t <= w1) length.push_back(cl.number(k, "length_over_dg"));
    }
    const graph::BlockAverage la = graph::block_average(length);
    r.length = {la.mean, la.std_error};
    double broken = 0.0;
    const CsvTable chains_csv = CsvTable::read(dir / "chains" / "chains.csv");
    for (std::size_t k = 0; k < chains_csv.rows(); ++k)
      if (!chains_csv.text(k, "broken_time").empty()) broken += 1.0;
    r.breaks = {broken, std::sqrt(broken)};
    results.push_back(r);
    if (on_result) on_result(r);
  }
  return results;
}

}  // namespace chainscope::apps
