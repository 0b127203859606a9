#include "apps/bench_suite.hpp"

#include <fmt/core.h>

#include <cmath>
#include <algorithm>
#include <map>
#include <tuple>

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

std::string rule_set(const std::string& rule) { return "basal.rule=" + rule; }

// The larger time steps of the ladder, as kinds and overrides.
std::vector<std::pair<std::string, std::string>> dt_ladder(double dt) {
  return {{"all skips, dt x2", fmt::format("run.dt={:.6g}", 2.0 * dt)},
          {"all skips, dt x4", fmt::format("run.dt={:.6g}", 4.0 * dt)},
          {"all skips, dt auto", "run.dt=auto"}};
}

// A report of a run of the bench; a missing one is the bench's own failure.
CsvTable report_table(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw sim::RuntimeFailure("bench: the report " + path.string() + " is missing");
  return read_csv_table(path);
}

double number(const CsvRow& row, const std::string& key, const std::filesystem::path& path) {
  return csv_number(row, key, path, 0);
}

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

struct Observable {
  const char* name;
  Measured BenchResult::*field;
};
constexpr Observable kObservables[] = {{"drag", &BenchResult::drag},
                                       {"z", &BenchResult::z},
                                       {"rho", &BenchResult::rho},
                                       {"length_over_dg", &BenchResult::length},
                                       {"breaks", &BenchResult::breaks}};

}  // namespace

std::string BenchVariant::name() const {
  std::string n = rule.empty() ? kind : fmt::format("{}: {}", rule, kind);
  if (seed != 0) n += fmt::format(", seed {}", seed);
  return n;
}

std::string bench_scene(bool quick) { return quick ? kQuickScene : kBenchScene; }

BenchPlan bench_plan(bool quick, const std::vector<std::string>& rules, double dt) {
  if (rules.empty()) throw sim::InputError("bench: no basal rule to run (--rule)");
  BenchPlan plan;
  auto& v = plan.variants;
  for (std::size_t r = 0; r < rules.size(); ++r) {
    const std::string& rule = rules[r];
    const auto add = [&](std::string kind, std::vector<std::string> sets, int threads = 1, double perturbation = 0.0) {
      sets.push_back(rule_set(rule));
      v.push_back({std::move(kind), std::move(sets), threads, perturbation, 0, rule, "reference"});
    };
    add("reference", kAllOff);
    if (r == 0 && !quick) {
      add("reference, x0 + 1e-10 m", kAllOff, 1, 1e-10);
      // frictionless_skip and basal_skip do nothing in the base physics (friction > 0, basal
      // friction on); their exactness is shown by the tests (Skips.*), so they are not run.
      for (const char* key : {"sleep", "skin_rebuild", "frame_skip"})
        add(fmt::format("only {}", key), all_off_but(fmt::format("speed.{}", key)));
    }
    add("all skips", {});
    if (r == 0) add("all skips, 2 threads", {}, 2);
    for (const auto& [kind, set] : dt_ladder(dt)) add(kind, {set});
  }
  return plan;
}

BenchPlan bench_ensemble_plan(BenchComparison comparison, int seeds, int first_seed, const std::vector<std::string>& rules,
                              double dt) {
  if (seeds < 2) throw sim::InputError(fmt::format("--seeds {}: an ensemble needs at least 2 seeds", seeds));
  if (first_seed < 1) throw sim::InputError(fmt::format("--first-seed {}: seeds start at 1", first_seed));
  if (rules.empty()) throw sim::InputError("bench: no basal rule to run (--rule)");
  BenchPlan plan;
  for (int s = first_seed; s < first_seed + seeds; ++s) {
    const auto seed = static_cast<std::uint64_t>(s);
    for (const std::string& rule : rules) {
      const auto add = [&](std::string kind, std::vector<std::string> sets, std::string baseline) {
        sets.push_back(rule_set(rule));
        plan.variants.push_back({std::move(kind), std::move(sets), 1, 0.0, seed, rule, std::move(baseline)});
      };
      if (comparison == BenchComparison::kSkips) {
        add("reference", kAllOff, "reference");
        add("all skips", {}, "reference");
      } else {
        add("all skips", {}, "all skips");
        for (const auto& [kind, set] : dt_ladder(dt)) add(kind, {set}, "all skips");
      }
    }
  }
  return plan;
}

PairedComparison compare_paired(const std::vector<double>& reference, const std::vector<double>& variant) {
  if (reference.size() != variant.size() || reference.empty())
    throw sim::InputError(fmt::format("paired comparison: {} reference and {} variant samples (need equal, > 0)",
                                      reference.size(), variant.size()));
  std::vector<double> d(reference.size());
  for (std::size_t k = 0; k < d.size(); ++k) d[k] = variant[k] - reference[k];
  return {reference.size(), mean_and_stderr(reference), mean_and_stderr(variant), mean_and_stderr(d)};
}

std::vector<EnsembleRow> summarise_ensemble(const std::vector<BenchResult>& results) {
  // (rule, kind, seed) -> result; every kind of a rule in the order it first appears.
  std::map<std::tuple<std::string, std::string, std::uint64_t>, const BenchResult*> by_key;
  std::vector<std::pair<std::string, std::string>> kinds;
  for (const BenchResult& r : results) {
    const BenchVariant& v = r.variant;
    if (!by_key.emplace(std::make_tuple(v.rule, v.kind, v.seed), &r).second)
      throw sim::InputError(fmt::format("ensemble: seed {} appears twice for `{}`", v.seed, v.name()));
    const std::pair<std::string, std::string> k{v.rule, v.kind};
    if (!v.is_baseline() && std::find(kinds.begin(), kinds.end(), k) == kinds.end()) kinds.push_back(k);
  }
  std::vector<EnsembleRow> out;
  for (const auto& [rule, kind] : kinds) {
    std::vector<const BenchResult*> variant, baseline;
    for (const BenchResult& r : results) {
      if (r.variant.rule != rule || r.variant.kind != kind) continue;
      const auto base = by_key.find(std::make_tuple(rule, r.variant.baseline_kind, r.variant.seed));
      if (base == by_key.end())
        throw sim::InputError(fmt::format("ensemble: `{}` has no `{}` run of its seed to be compared with", r.variant.name(),
                                          r.variant.baseline_kind));
      variant.push_back(&r);
      baseline.push_back(base->second);
    }
    for (const Observable& o : kObservables) {
      std::vector<double> b, x;
      for (std::size_t k = 0; k < variant.size(); ++k) {
        b.push_back((baseline[k]->*o.field).value);
        x.push_back((variant[k]->*o.field).value);
      }
      EnsembleRow row{rule, kind, variant.front()->variant.baseline_kind, o.name, compare_paired(b, x), std::nan(""), false,
                      false};
      const std::string name = o.name;
      if (name == "drag") row.bar = 0.02 * std::fabs(row.comparison.reference.value);
      if (name == "z" || name == "rho") row.bar = 0.01;
      if (std::isfinite(row.bar)) {
        row.within = std::fabs(row.comparison.difference.value) < row.bar;
        row.resolved = row.comparison.difference.stderr_ < 0.5 * row.bar;
      }
      out.push_back(std::move(row));
    }
  }
  return out;
}

std::vector<BenchResult> read_bench_table(const std::filesystem::path& path) {
  const CsvTable t = read_csv_table(path);
  for (const char* c : {"kind", "baseline", "rule", "seed", "threads", "drag_mean", "z_mean", "rho_mean", "length_over_dg",
                        "breaks"})
    if (std::find(t.columns.begin(), t.columns.end(), c) == t.columns.end())
      throw sim::InputError(fmt::format("{}: no column `{}`: not a table of `chainscope bench --seeds`", path.string(), c));
  std::vector<BenchResult> out;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const CsvRow& row = t.rows[k];
    const std::size_t line = k + 2;
    const auto num = [&](const char* column) { return csv_number(row, column, path, line); };
    const auto text = [&](const char* column) {
      const auto it = row.find(column);
      return it == row.end() ? std::string() : it->second;
    };
    BenchResult r;
    r.variant.kind = text("kind");
    r.variant.baseline_kind = text("baseline");
    r.variant.rule = text("rule");
    r.variant.threads = static_cast<int>(num("threads"));
    const double seed = num("seed");
    if (!(seed >= 0) || seed != std::floor(seed))
      throw sim::InputError(fmt::format("{}: row {}: seed `{}` is not a seed number", path.string(), line, text("seed")));
    r.variant.seed = static_cast<std::uint64_t>(seed);
    r.dt = num("dt");
    r.grains = static_cast<std::size_t>(num("grains"));
    r.steps = static_cast<std::int64_t>(num("steps"));
    r.wall_seconds = num("wall_seconds");
    r.ns_per_grain_step = num("ns_per_grain_step");
    r.awake_fraction = num("awake_fraction");
    r.rebuilds = static_cast<std::int64_t>(num("rebuilds"));
    r.drag = {num("drag_mean"), num("drag_stderr")};
    r.z = {num("z_mean"), num("z_stderr")};
    r.rho = {num("rho_mean"), num("rho_stderr")};
    r.length = {num("length_over_dg"), num("length_stderr")};
    r.breaks = {num("breaks"), std::sqrt(num("breaks"))};
    out.push_back(std::move(r));
  }
  return out;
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
    const sim::Scene scene = sim::load_scene_string(plan.scene_toml, plan.scene_origin, plan.scene_dir, sets);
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
    const sim::Scene scene = sim::load_scene_string(plan.scene_toml, plan.scene_origin, plan.scene_dir, overrides);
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
    const auto drag_path = dir / "drag" / "drag_summary.csv";
    const auto ds = report_table(drag_path).rows;
    if (!ds.empty()) r.drag = {number(ds[0], "mean", drag_path), number(ds[0], "stderr", drag_path)};
    double w0 = 0.0, w1 = 0.0;
    const auto fabric_path = dir / "fabric" / "fabric_summary.csv";
    for (const auto& row : report_table(fabric_path).rows) {
      if (row.at("network") != "all" || row.at("region") != "roi") continue;
      r.z = {number(row, "z_mean", fabric_path), number(row, "z_stderr", fabric_path)};
      r.rho = {number(row, "rho_mean", fabric_path), number(row, "rho_stderr", fabric_path)};
      w0 = number(row, "window_start", fabric_path);
      w1 = number(row, "window_end", fabric_path);
    }
    std::vector<double> length;
    const auto length_path = dir / "fabric" / "chain_length.csv";
    for (const auto& row : report_table(length_path).rows) {
      const double t = number(row, "time", length_path);
      if (t >= w0 && t <= w1) length.push_back(number(row, "length_over_dg", length_path));
    }
    const graph::BlockAverage la = graph::block_average(length);
    r.length = {la.mean, la.std_error};
    double broken = 0.0;
    for (const auto& row : report_table(dir / "chains" / "chains.csv").rows)
      if (!row.at("broken_time").empty()) broken += 1.0;
    r.breaks = {broken, std::sqrt(broken)};
    results.push_back(r);
    if (on_result) on_result(r);
  }
  return results;
}

}  // namespace chainscope::apps
