#include "apps/bench_suite.hpp"

#include <fmt/core.h>

#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <tuple>

#include "sim/io/csv_table.hpp"
#include "apps/reported_run.hpp"
#include "apps/run_metrics.hpp"
#include "apps/sweep_plan.hpp"
#include "graph/network.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/run_reader.hpp"
#include "sim/run_state.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/simulation.hpp"
#include "sim/io/whole_file.hpp"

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
width = 0.080
height = 0.080
[intruder]
start = [-0.020, 0.0]
end = [-0.008, 0.0]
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

// The rungs of dt_ladder named in `rungs` ("x2", "x4", "auto": the kind's last word), in the
// ladder's order; all of them when `rungs` is empty.
std::vector<std::pair<std::string, std::string>> dt_rungs(double dt, const std::vector<std::string>& rungs) {
  const auto all = dt_ladder(dt);
  const auto name = [](const std::pair<std::string, std::string>& rung) { return rung.first.substr(rung.first.rfind(' ') + 1); };
  for (const std::string& r : rungs)
    if (std::none_of(all.begin(), all.end(), [&](const auto& rung) { return name(rung) == r; }))
      throw sim::InputError(fmt::format("--rung {}: not a rung of the ladder (x2, x4, auto)", r));
  std::vector<std::pair<std::string, std::string>> chosen;
  for (const auto& rung : all)
    if (rungs.empty() || std::find(rungs.begin(), rungs.end(), name(rung)) != rungs.end()) chosen.push_back(rung);
  return chosen;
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
                              double dt, const std::vector<std::string>& rungs) {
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
        for (const auto& [kind, set] : dt_rungs(dt, rungs)) add(kind, {set}, "all skips");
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
  return {reference.size(), ensemble_mean(reference), ensemble_mean(variant), ensemble_mean(d)};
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
    std::string baseline_kind;
    std::size_t failed = 0;
    for (const BenchResult& r : results) {
      if (r.variant.rule != rule || r.variant.kind != kind) continue;
      const auto base = by_key.find(std::make_tuple(rule, r.variant.baseline_kind, r.variant.seed));
      if (base == by_key.end())
        throw sim::InputError(fmt::format("ensemble: `{}` has no `{}` run of its seed to be compared with", r.variant.name(),
                                          r.variant.baseline_kind));
      baseline_kind = r.variant.baseline_kind;
      failed += r.failed() ? 1 : 0;
      if (r.failed() || base->second->failed()) continue;
      variant.push_back(&r);
      baseline.push_back(base->second);
    }
    for (const Observable& o : kObservables) {
      std::vector<double> b, x;
      for (std::size_t k = 0; k < variant.size(); ++k) {
        b.push_back((baseline[k]->*o.field).value);
        x.push_back((variant[k]->*o.field).value);
      }
      const Measured none{std::nan(""), std::nan("")};
      EnsembleRow row{rule,         kind,  baseline_kind, o.name, {0, none, none, none}, std::nan(""), false, false,
                      failed};
      if (!variant.empty()) row.comparison = compare_paired(b, x);
      const std::string name = o.name;
      if (name == "drag") row.bar = 0.02 * std::fabs(row.comparison.reference.value);
      if ((name == "z" || name == "rho") && !variant.empty()) row.bar = 0.01;  // no pairs: nothing to judge
      if (std::isfinite(row.bar)) {
        row.within = failed == 0 && std::fabs(row.comparison.difference.value) < row.bar;
        row.resolved = row.comparison.difference.stderr_ < 0.5 * row.bar;
      }
      out.push_back(std::move(row));
    }
  }
  return out;
}

std::vector<BenchResult> read_bench_table(const std::filesystem::path& path) {
  const sim::CsvTable t = sim::read_csv_table(path);
  for (const char* c : {"kind", "baseline", "rule", "seed", "threads", "drag_mean", "z_mean", "rho_mean", "length_over_dg",
                        "breaks"})
    if (std::find(t.columns.begin(), t.columns.end(), c) == t.columns.end())
      throw sim::InputError(fmt::format("{}: no column `{}`: not a table of `chainscope bench --seeds`", path.string(), c));
  std::vector<BenchResult> out;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    const sim::CsvRow& row = t.rows[k];
    const std::size_t line = k + 2;
    const auto num = [&](const char* column) { return sim::csv_number(row, column, path, line); };
    const auto text = [&](const char* column) {
      const auto it = row.find(column);
      return it == row.end() ? std::string() : it->second;
    };
    BenchResult r;
    r.variant.kind = text("kind");
    r.variant.baseline_kind = text("baseline");
    r.variant.rule = text("rule");
    r.variant.threads = static_cast<int>(num("threads"));
    std::istringstream sets(text("overrides"));  // written space-separated (a KEY=VALUE holds no space)
    for (std::string set; sets >> set;) r.variant.overrides.push_back(set);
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
    r.failure = text("failure");  // absent from tables written before the column was
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<BenchResult> read_bench_tables(const std::vector<std::string>& paths) {
  std::vector<BenchResult> all;
  for (const auto& f : paths) {
    auto part = read_bench_table(f);
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

bool same_measurements(const BenchResult& a, const BenchResult& b) {
  // An observable a run could not measure (no chains: no length) is NaN in both.
  const auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  return a.grains == b.grains && a.steps == b.steps && same(a.drag.value, b.drag.value) && same(a.z.value, b.z.value) &&
         same(a.rho.value, b.rho.value) && same(a.length.value, b.length.value) &&
         same(a.breaks.value, b.breaks.value);
}

std::vector<BenchResult> without_repeats(const std::vector<BenchResult>& results) {
  std::vector<BenchResult> out;
  for (const BenchResult& r : results) {
    const auto same = std::find_if(out.begin(), out.end(), [&](const BenchResult& o) {
      return o.variant.is_run(r.variant) && o.variant.overrides == r.variant.overrides && o.failed() == r.failed() &&
             (r.failed() ? o.failure == r.failure : same_measurements(o, r));
    });
    if (same == out.end()) out.push_back(r);
  }
  return out;
}

std::vector<BenchResult> take_earlier_baselines(BenchPlan& plan, const std::vector<BenchResult>& earlier, double dt) {
  const auto same_run = [dt](const BenchVariant& v, const BenchResult& e) {
    return v.is_baseline() && e.variant.is_baseline() && !e.failed() && e.variant.is_run(v) && e.variant.threads == v.threads && e.variant.overrides == v.overrides &&
           std::fabs(e.dt - dt) <= 1e-12 * dt;
  };
  std::vector<BenchResult> taken;
  std::vector<BenchVariant> to_run;
  for (const BenchVariant& v : plan.variants) {
    const BenchResult* found = nullptr;
    for (const BenchResult& e : earlier) {
      if (!same_run(v, e)) continue;
      if (found && !same_measurements(*found, e))
        throw sim::InputError(fmt::format("--baselines: `{}` appears twice in the tables, with different numbers "
                                          "(<F_D> {} and {} N): tables of different scenes or builds",
                                          v.name(), found->drag.value, e.drag.value));
      if (!found) found = &e;
    }
    if (!found) {
      to_run.push_back(v);
      continue;
    }
    BenchResult r = *found;
    r.variant = v;  // the plan's own description (perturbation, overrides as planned)
    taken.push_back(std::move(r));
  }
  plan.variants = std::move(to_run);
  return taken;
}

namespace {

// The packing a seed's runs start from: packed and relaxed once with the bench scene's
// settings, positions at rest.
std::filesystem::path packing_file(const std::filesystem::path& work_dir, std::uint64_t seed) {
  return work_dir / (seed == 0 ? std::string("bench_grains.csv") : fmt::format("bench_grains_seed{}.csv", seed));
}

void write_packing(const BenchPlan& plan, const std::filesystem::path& work_dir, std::uint64_t seed) {
  // An earlier attempt's packing (renamed into place whole) is the same packing.
  if (std::filesystem::exists(packing_file(work_dir, seed))) return;
  std::vector<std::string> sets;
  if (seed != 0) sets.push_back(fmt::format("grains.seed={}", seed));
  const sim::Scene scene = sim::load_scene_string(plan.scene_toml, plan.scene_origin, plan.scene_dir, sets);
  sim::Simulation s(scene, sim::scene_to_toml(scene), 1);
  s.prepare();
  const auto& g = s.world().grains();
  std::vector<sim::GrainInit> out;
  for (std::size_t k = 0; k < g.size(); ++k) out.push_back({g.x[k], g.y[k], g.radius[k], 0.0, 0.0, 0.0});
  const std::filesystem::path part(packing_file(work_dir, seed).string() + ".part");
  sim::write_grain_file(part, out);
  std::filesystem::rename(part, packing_file(work_dir, seed));
}

std::string measured_text(const BenchResult& r);
BenchResult from_measured_text(const BenchVariant& v, const std::string& text);

// What a finished run leaves in its folder: measured_text() of its result.
constexpr const char* kMeasured = "measured.txt";
// What a failed run leaves there: its message. A failed run sends kFailedPrefix + message.
constexpr const char* kFailed = "failed.txt";
constexpr const char* kFailedPrefix = "failed: ";

// The run's part of a result: what its summary says (the observables come from its reports).
BenchResult of_run(const BenchVariant& v, double dt, const sim::RunSummary& sum) {
  BenchResult r;
  r.variant = v;
  r.dt = dt;
  r.grains = sum.grains;
  r.steps = sum.steps;
  r.wall_seconds = sum.wall_seconds;
  r.ns_per_grain_step = sum.ns_per_grain_step;
  r.awake_fraction = sum.awake_fraction;
  r.rebuilds = sum.neighbour_builds;
  return r;
}

// Variant i from its seed's packing, run from the start in `dir`.
BenchResult fresh_variant(const BenchPlan& plan, const std::filesystem::path& work_dir, const std::filesystem::path& dir,
                          std::size_t i) {
  const BenchVariant& v = plan.variants[i];
  std::filesystem::path grains = packing_file(work_dir, v.seed);
  if (v.perturbation != 0.0) {
    auto g = sim::read_grain_file(grains);
    g.front().x += v.perturbation;
    grains = work_dir / fmt::format("bench_grains_{:02}.csv", i);
    sim::write_grain_file(grains, g);
  }
  auto overrides = with(v.overrides, {"grains.file=" + grains.string()});
  const sim::Scene scene = sim::load_scene_string(plan.scene_toml, plan.scene_origin, plan.scene_dir, overrides);
  std::filesystem::remove_all(dir);  // what a run killed before its first checkpoint left
  std::filesystem::create_directories(dir);
  sim::Simulation sim(scene, sim::scene_to_toml(scene), v.threads);
  sim.prepare();
  const sim::RunSummary sum = run_with_reports(sim, scene, dir, false);

  return of_run(v, sim.info().dt, sum);
}

// The result of variant i from a run killed in an earlier attempt, finished from its
// checkpoint (docs/run_file.md, section 6).
BenchResult resumed_variant(const BenchPlan& plan, const std::filesystem::path& dir, std::size_t i) {
  const BenchVariant& v = plan.variants[i];
  const sim::RunSummary sum = resume_with_reports(dir, v.threads, false);
  return of_run(v, sim::RunReader(dir / "run.h5").info().dt, sum);
}

// Runs variant i from its seed's packing in work_dir/run<i>; an earlier attempt's finished
// run is taken as it is, a killed one resumed from its checkpoint if it has one.
BenchResult run_variant(const BenchPlan& plan, const std::filesystem::path& work_dir, std::size_t i) {
  const BenchVariant& v = plan.variants[i];
  const std::filesystem::path dir = work_dir / fmt::format("run{:02}", i);
  if (std::filesystem::exists(dir / kMeasured)) return from_measured_text(v, sim::read_whole_file(dir / kMeasured));
  std::optional<BenchResult> resumed;
  if (std::filesystem::exists(dir / "run.h5.part") && std::filesystem::exists(sim::run_state_path(dir / "run.h5"))) {
    try {
      resumed = resumed_variant(plan, dir, i);
      fmt::print("bench: {} resumed from its checkpoint\n", v.name());
    } catch (const sim::InputError& e) {
      fmt::print(stderr, "bench: {} cannot be resumed ({}); it runs again from the start\n", v.name(), e.what());
    }
  }
  BenchResult r = resumed ? *resumed : fresh_variant(plan, work_dir, dir, i);
  const RunMetrics m = read_run_metrics(dir);
  r.drag = m.drag;
  r.z = m.z[static_cast<std::size_t>(graph::Network::kAll)];
  r.rho = m.rho[static_cast<std::size_t>(graph::Network::kAll)];
  r.length = m.length;
  r.breaks = m.breaks;
  if (!sim::write_whole_file(dir / kMeasured, measured_text(r)))
    throw sim::RuntimeFailure(fmt::format("bench: cannot write {}", (dir / kMeasured).string()));
  std::filesystem::remove(dir / kFailed);  // an earlier attempt's
  return r;
}

// What a rank sends rank 0 of a run: the measured numbers, space-separated, each in its
// shortest round-trip form (the variant is known from the task's number).
std::string measured_text(const BenchResult& r) {
  return fmt::format("{} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {} {}", r.dt, r.grains, r.steps, r.wall_seconds,
                     r.ns_per_grain_step, r.awake_fraction, r.rebuilds, r.drag.value, r.drag.stderr_, r.z.value,
                     r.z.stderr_, r.rho.value, r.rho.stderr_, r.length.value, r.length.stderr_, r.breaks.value,
                     r.breaks.stderr_);
}

BenchResult from_measured_text(const BenchVariant& v, const std::string& text) {
  if (text.starts_with(kFailedPrefix)) {
    BenchResult r;
    r.variant = v;
    r.dt = r.wall_seconds = r.ns_per_grain_step = r.awake_fraction = std::nan("");
    for (Measured* m : {&r.drag, &r.z, &r.rho, &r.length, &r.breaks}) *m = {std::nan(""), std::nan("")};
    r.failure = text.substr(std::string_view(kFailedPrefix).size());
    return r;
  }
  std::vector<double> x;
  const char* p = text.c_str();
  for (char* end = nullptr;; p = end) {
    const double d = std::strtod(p, &end);
    if (end == p) break;
    x.push_back(d);
  }
  if (x.size() != 17) throw sim::RuntimeFailure(fmt::format("bench: the run of `{}` sent `{}`", v.name(), text));
  BenchResult r;
  r.variant = v;
  std::size_t k = 0;
  r.dt = x[k++];
  r.grains = static_cast<std::size_t>(x[k++]);
  r.steps = static_cast<std::int64_t>(x[k++]);
  r.wall_seconds = x[k++];
  r.ns_per_grain_step = x[k++];
  r.awake_fraction = x[k++];
  r.rebuilds = static_cast<std::int64_t>(x[k++]);
  for (Measured* m : {&r.drag, &r.z, &r.rho, &r.length, &r.breaks}) {
    m->value = x[k++];
    m->stderr_ = x[k++];
  }
  return r;
}

}  // namespace

std::string plan_fingerprint(const BenchPlan& plan) {
  std::string text = plan.scene_toml + "\n";
  for (const BenchVariant& v : plan.variants) {
    text += fmt::format("{} | threads {} | perturbation {} | seed {} |", v.name(), v.threads, v.perturbation, v.seed);
    for (const std::string& o : v.overrides) text += " " + o;
    text += "\n";
  }
  return text;
}

void write_packings(const BenchPlan& plan, const std::filesystem::path& work_dir, WorkQueue& queue) {
  std::filesystem::create_directories(work_dir);
  std::vector<std::uint64_t> seeds;
  for (const BenchVariant& v : plan.variants)
    if (std::find(seeds.begin(), seeds.end(), v.seed) == seeds.end()) seeds.push_back(v.seed);
  std::vector<std::size_t> order(seeds.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  queue.run(order, [&](std::size_t k) {
    write_packing(plan, work_dir, seeds[k]);
    return std::string();
  });
}

std::size_t packing_grains(const std::filesystem::path& work_dir, std::uint64_t seed) {
  return sim::read_grain_file(packing_file(work_dir, seed)).size();
}

std::vector<BenchResult> run_bench(const BenchPlan& plan, const std::filesystem::path& work_dir, WorkQueue& queue,
                                   const std::function<void(const BenchResult&)>& on_result) {
  // First every seed's packing (none left to write if the caller wrote them), then the runs.
  write_packings(plan, work_dir, queue);
  // The runs longest first (grains x steps: the larger time steps last).
  std::vector<std::size_t> order(plan.variants.size(), 0);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> cost(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    cost[i] = estimated_run_cost(
        sim::load_scene_string(plan.scene_toml, plan.scene_origin, plan.scene_dir, plan.variants[i].overrides));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  const std::vector<std::string> sent = queue.run(order, [&](std::size_t i) {
    try {
      const BenchResult r = run_variant(plan, work_dir, i);
      fmt::print("bench: rank {}: {} done in {:.1f} s\n", queue.rank(), r.variant.name(), r.wall_seconds);
      std::fflush(stdout);
      return measured_text(r);
    } catch (const sim::RuntimeFailure& e) {
      // A run that fails (a blow-up: a time step too long, an overload; or a full disk) is a
      // result of the bench: kept with its message, and the other runs go on. A rerun of the
      // bench in the same work folder tries it again.
      const std::filesystem::path dir = work_dir / fmt::format("run{:02}", i);
      std::filesystem::create_directories(dir);
      sim::write_whole_file(dir / kFailed, std::string(e.what()) + "\n");
      fmt::print(stderr, "bench: rank {}: {} failed: {}\n", queue.rank(), plan.variants[i].name(), e.what());
      std::fflush(stderr);
      return kFailedPrefix + std::string(e.what());
    }
  });
  std::vector<BenchResult> results;
  if (!queue.is_root()) return results;
  for (std::size_t i = 0; i < plan.variants.size(); ++i) {
    results.push_back(from_measured_text(plan.variants[i], sent[i]));
    if (on_result) on_result(results.back());
  }
  return results;
}

std::vector<BenchResult> finished_runs(const BenchPlan& plan, const std::filesystem::path& work_dir,
                                       const std::vector<BenchResult>& earlier) {
  std::vector<BenchResult> finished;
  for (std::size_t i = 0; i < plan.variants.size(); ++i) {
    const std::filesystem::path dir = work_dir / fmt::format("run{:02}", i);
    if (std::filesystem::exists(dir / kMeasured)) {
      finished.push_back(from_measured_text(plan.variants[i], sim::read_whole_file(dir / kMeasured)));
    } else if (std::filesystem::exists(dir / kFailed)) {
      std::string message = sim::read_whole_file(dir / kFailed);
      while (!message.empty() && message.back() == '\n') message.pop_back();
      finished.push_back(from_measured_text(plan.variants[i], kFailedPrefix + message));
    }
  }
  const auto has_baseline = [&](const BenchResult& r) {
    const auto is_its = [&](const BenchResult& b) { return r.variant.has_baseline(b.variant); };
    return std::any_of(finished.begin(), finished.end(), is_its) || std::any_of(earlier.begin(), earlier.end(), is_its);
  };
  std::vector<BenchResult> paired;
  for (const BenchResult& r : finished)
    if (has_baseline(r)) paired.push_back(r);
  return paired;
}

}  // namespace chainscope::apps
