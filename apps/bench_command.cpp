// chainscope bench [--quick | --scene SCENE.toml] [--rule R]... [--seeds N [--first-seed K] [--compare skips|dt]
//                  [--baselines TABLE.csv...]] [--set KEY=VALUE ...] [-o bench/results/<machine>.csv] [--work-dir DIR] [--keep]
// chainscope bench --combine TABLE.csv... [-o SUMMARY.csv]
// chainscope bench (the same options as the stopped bench) --work-dir DIR --finished
#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <utility>

#include "apps/bench_suite.hpp"
#include "apps/commands.hpp"
#include "apps/plot.hpp"
#include "sim/io/csv_writer.hpp"
#include "apps/work_queue.hpp"
#include "sim/model/errors.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/io/whole_file.hpp"

namespace chainscope::apps {

namespace {

struct BenchOptions {
  bool quick = false;
  std::string scene;                  // a user's bench scene instead of the built-in one
  std::vector<std::string> rules;     // basal.rule values to run (default: see add_bench_command)
  std::string compare = "skips";      // the ensemble's comparison
  std::vector<std::string> rungs;     // --compare dt: the larger time steps to run (default: all)
  std::vector<std::string> combine;   // run tables of earlier ensembles to summarise together
  std::vector<std::string> baselines; // run tables whose baseline runs are taken instead of run again
  std::string output;  // default bench/results/<machine>.csv
  std::string machine;
  std::string work_dir;
  bool keep = false;
  int seeds = 0;  // > 0: the ensemble plan
  int first_seed = 1;
  std::vector<std::string> sets;  // KEY=VALUE on top of every variant
  bool finished = false;          // summarise what an earlier attempt in --work-dir finished; run nothing
};

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0 || buf[0] == 0) return "machine";
  return buf;
}

// Error of a variant against the reference, absolute and in reference standard errors.
struct Error {
  double abs, sigmas;
};
Error error_of(const Measured& v, const Measured& ref) {
  const double d = v.value - ref.value;
  return {d, ref.stderr_ > 0 ? std::fabs(d) / ref.stderr_ : std::nan("")};
}

void print_header() {
  fmt::print("{:<34} {:>3} {:>9} {:>8} {:>7} {:>6} {:>6} {:>9} {:>7} {:>6} {:>6} {:>6} {:>7} {:>6} {:>6} {:>6} {:>6}\n",
             "variant", "thr", "dt (s)", "wall (s)", "ns/g-s", "awake", "rebld", "<F_D> N", "err %", "/se", "<Z>",
             "/se", "<rho>", "/se", "L/d_g", "/se", "brk");
}

// The result a result's errors are read against: the run of its baseline kind with the same
// rule and seed (itself for a baseline). Throws if it has not been run.
const BenchResult& baseline_of(const BenchResult& r, const std::vector<BenchResult>& all) {
  for (const BenchResult& b : all)
    if (r.variant.has_baseline(b.variant)) return b;
  throw sim::RuntimeFailure(fmt::format("bench: `{}` has no `{}` run to compare with", r.variant.name(), r.variant.baseline_kind));
}

void print_row(const BenchResult& r, const BenchResult& ref) {
  if (r.failed()) {
    fmt::print("{:<34} failed: {}\n", r.variant.name(), r.failure);
    std::fflush(stdout);
    return;
  }
  const Error ef = error_of(r.drag, ref.drag), ez = error_of(r.z, ref.z), er = error_of(r.rho, ref.rho),
              el = error_of(r.length, ref.length);
  fmt::print("{:<34} {:>3} {:>9.3g} {:>8.1f} {:>7.2f} {:>6.3f} {:>6} {:>9.4g} {:>+7.2f} {:>6.2f} {:>6.3f} {:>6.2f} {:>7.4f} "
             "{:>6.2f} {:>6.2f} {:>6.2f} {:>6.0f}\n",
             r.variant.name(), r.variant.threads, r.dt, r.wall_seconds, r.ns_per_grain_step, r.awake_fraction, r.rebuilds,
             r.drag.value, 100.0 * ef.abs / ref.drag.value, ef.sigmas, r.z.value, ez.sigmas, r.rho.value, er.sigmas,
             r.length.value, el.sigmas, r.breaks.value);
  std::fflush(stdout);
}

// Every run with its errors against its baseline. `read_bench_table` reads this back.
void write_csv(const std::filesystem::path& path, const std::string& machine, const std::vector<BenchResult>& rs) {
  sim::CsvWriter w(path, {"machine", "variant", "kind", "baseline", "rule", "threads", "overrides", "dt", "grains", "steps",
                     "wall_seconds", "ns_per_grain_step", "awake_fraction", "rebuilds", "drag_mean", "drag_stderr",
                     "drag_error", "drag_error_rel", "drag_error_sigmas", "z_mean", "z_stderr", "z_error", "z_error_sigmas",
                     "rho_mean", "rho_stderr", "rho_error", "rho_error_sigmas", "length_over_dg", "length_stderr",
                     "length_error", "length_error_sigmas", "breaks", "breaks_error", "breaks_error_sigmas", "seed",
                     "failure"});
  for (const BenchResult& r : rs) {
    const BenchResult& ref = baseline_of(r, rs);
    std::string sets;
    for (const auto& s : r.variant.overrides) sets += (sets.empty() ? "" : " ") + s;
    const Error ef = error_of(r.drag, ref.drag), ez = error_of(r.z, ref.z), er = error_of(r.rho, ref.rho),
                el = error_of(r.length, ref.length), eb = error_of(r.breaks, ref.breaks);
    w.row(machine, r.variant.name(), r.variant.kind, r.variant.baseline_kind, r.variant.rule, r.variant.threads, sets, r.dt,
          r.grains, r.steps, r.wall_seconds, r.ns_per_grain_step, r.awake_fraction, r.rebuilds, r.drag.value,
          r.drag.stderr_, ef.abs, ef.abs / ref.drag.value, ef.sigmas, r.z.value, r.z.stderr_, ez.abs, ez.sigmas,
          r.rho.value, r.rho.stderr_, er.abs, er.sigmas, r.length.value, r.length.stderr_, el.abs, el.sigmas,
          r.breaks.value, eb.abs, eb.sigmas, r.variant.seed, r.failure);
  }
}

// Run time against error: one panel per observable, |error| in baseline standard errors.
void draw(const std::filesystem::path& path, const std::vector<BenchResult>& rs) {
  plot::Figure fig(2, 2, 1200, 900);
  fig.title = "chainscope bench: wall time against error (baseline: every skip off, the scene's dt, per rule)";
  const auto panel = [&](int row, int col, const char* title, auto measured) {
    auto& ax = fig.panel(row, col);
    ax.title = title;
    ax.xlabel = "wall time (s)";
    ax.ylabel = "|error| / baseline stderr";
    ax.ymin = 0.0;
    std::size_t colour = 0;
    for (const auto& r : rs) {
      if (r.failed()) continue;  // no wall time to place it at
      const Error e = error_of(measured(r), measured(baseline_of(r, rs)));
      auto& l = ax.add_line(fmt::format("{} ({} thr)", r.variant.name(), r.variant.threads), {r.wall_seconds},
                            {std::isfinite(e.sigmas) ? e.sigmas : 0.0});
      l.color = plot::kPalette[colour % std::size(plot::kPalette)];
      l.markers = colour >= std::size(plot::kPalette) ? plot::Marker::kSquare : plot::Marker::kCircle;
      ++colour;
    }
    ax.legend = row == 0 && col == 0;
  };
  panel(0, 0, "<F_D>", [](const BenchResult& r) { return r.drag; });
  panel(0, 1, "<Z> (ROI, all contacts)", [](const BenchResult& r) { return r.z; });
  panel(1, 0, "<rho> (ROI, all contacts)", [](const BenchResult& r) { return r.rho; });
  panel(1, 1, "<L>/d_g", [](const BenchResult& r) { return r.length; });
  plot::save(fig, path);
}

// The ensemble summary: each variant against its baseline, paired by seed, with the bars of
// summarise_ensemble.
void write_summary(const std::filesystem::path& path, const std::string& machine, const std::vector<EnsembleRow>& rows) {
  sim::CsvWriter w(path, {"machine", "rule", "variant", "baseline", "observable", "pairs", "baseline_mean", "baseline_stderr",
                     "variant_mean", "variant_stderr", "difference", "difference_stderr", "bar", "within_bar", "resolved",
                     "failed"});
  fmt::print("\nensemble, paired by seed (variant - baseline, same packing):\n");
  fmt::print("{:<8} {:<20} {:<11} {:<15} {:>5} {:>11} {:>9} {:>11} {:>9} {:>11} {:>9} {:>9} {:>6} {:>8} {:>6}\n", "rule",
             "variant", "baseline", "observable", "pairs", "baseline", "se", "variant", "se", "difference", "se", "bar",
             "within", "resolved", "failed");
  for (const EnsembleRow& r : rows) {
    const PairedComparison& c = r.comparison;
    const bool judged = std::isfinite(r.bar);
    const auto verdict = [&](bool b) { return judged ? (b ? "yes" : "no") : ""; };
    fmt::print(
        "{:<8} {:<20} {:<11} {:<15} {:>5} {:>11.5g} {:>9.3g} {:>11.5g} {:>9.3g} {:>+11.4g} {:>9.3g} {:>9.3g} {:>6} {:>8} {:>6}\n",
        r.rule, r.kind, r.baseline_kind, r.observable, c.pairs, c.reference.value, c.reference.stderr_, c.variant.value,
        c.variant.stderr_, c.difference.value, c.difference.stderr_, r.bar, judged ? verdict(r.within) : "-",
        judged ? verdict(r.resolved) : "-", r.failed);
    w.row(machine, r.rule, r.kind, r.baseline_kind, r.observable, c.pairs, c.reference.value, c.reference.stderr_,
          c.variant.value, c.variant.stderr_, c.difference.value, c.difference.stderr_, r.bar, verdict(r.within),
          verdict(r.resolved), r.failed);
  }
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The time step the ladder multiplies: the bench scene's run.dt, which must be a number.
double scene_dt(const BenchPlan& plan, const std::vector<std::string>& sets) {
  const sim::Scene scene = sim::load_scene_string(plan.scene_toml, plan.scene_origin, plan.scene_dir, sets);
  if (!scene.run.dt)
    throw sim::InputError(fmt::format("{}: run.dt = \"auto\": the bench reads time steps against the scene's, so it needs "
                                      "run.dt as a number of seconds",
                                      plan.scene_origin));
  return *scene.run.dt;
}

void combine(const BenchOptions& o, const std::string& machine) {
  if (o.output.empty()) throw sim::InputError("--combine: give the summary's file name with -o SUMMARY.csv");
  if (std::filesystem::exists(o.output))
    throw sim::InputError(fmt::format("-o {}: exists; give a new file name", o.output));
  std::vector<BenchResult> all = read_bench_tables(o.combine);
  const std::size_t rows_read = all.size();
  all = without_repeats(all);  // a baseline in two tables (one of them written with --baselines) counts once
  const auto rows = summarise_ensemble(all);  // checks the pairing before anything is written
  write_summary(o.output, machine, rows);
  fmt::print("summary of {} runs from {} tables ({} rows): {}\n", all.size(), o.combine.size(), rows_read, o.output);
}

// The table of the results (and the ensemble's summary, or the single runs' figure) next to it.
void write_results(const BenchOptions& o, const std::string& machine, const std::filesystem::path& out,
                   const std::vector<BenchResult>& results) {
  fmt::print("grains {}, steps {} (first run); errors against each run's baseline, '/se' in its standard errors\n",
             results.front().grains, results.front().steps);
  write_csv(out, machine, results);
  if (o.seeds > 0) {
    std::filesystem::path summary = out;
    summary.replace_filename(out.stem().string() + "-summary.csv");
    write_summary(summary, machine, summarise_ensemble(results));
    fmt::print("runs: {}\nsummary: {}\n", out.string(), summary.string());
  } else {
    std::filesystem::path png = out;
    png.replace_extension(".png");
    draw(png, results);
    fmt::print("results: {}\nfigure: {}\n", out.string(), png.string());
  }
}

// The runs of this bench and the baselines taken from earlier tables, in the order the plan
// had before the baselines were taken out (`planned`).
std::vector<BenchResult> in_plan_order(const std::vector<BenchVariant>& planned, const std::vector<BenchResult>& earlier,
                                       const std::vector<BenchResult>& ran) {
  std::vector<BenchResult> all;
  for (const BenchVariant& v : planned)
    for (const auto* part : {&earlier, &ran})
      for (const BenchResult& r : *part)
        if (r.variant.is_run(v)) all.push_back(r);
  return all;
}

// --finished: the table and summary of the runs an earlier attempt of the plan finished in
// `work`, each with its baseline; nothing is run and the folder is left as it is.
void summarise_finished(const BenchOptions& o, const std::string& machine, const std::filesystem::path& out,
                        const BenchPlan& plan, const std::filesystem::path& work, const std::vector<BenchVariant>& planned,
                        const std::vector<BenchResult>& earlier) {
  // What it writes must be new: a summary of part of a bench never replaces a table.
  std::filesystem::path summary = out;
  summary.replace_filename(out.stem().string() + (o.seeds > 0 ? "-summary.csv" : ".png"));
  for (const auto& f : {out, summary})
    if (std::filesystem::exists(f)) throw sim::InputError(fmt::format("--finished: -o {}: {} exists; give a new file name", out.string(), f.string()));
  const std::vector<BenchResult> there = finished_runs(plan, work, earlier);
  if (there.empty())
    throw sim::InputError(fmt::format("--work-dir {}: no run there has finished together with its baseline yet",
                                      work.string()));
  fmt::print("chainscope bench: {} of {} runs finished in {} (with their baselines); nothing is run\n", there.size(),
             plan.variants.size(), work.string());
  const std::vector<BenchResult> results = in_plan_order(planned, earlier, there);
  print_header();
  for (const BenchResult& r : results) print_row(r, baseline_of(r, results));
  write_results(o, machine, out, results);
}

// --baselines: the plan's baseline runs that the given tables hold, taken out of the plan.
std::vector<BenchResult> take_baselines(const BenchOptions& o, BenchPlan& plan, double dt) {
  if (o.baselines.empty()) return {};
  return take_earlier_baselines(plan, read_bench_tables(o.baselines), dt);  // the rungs are always left to run
}

// A taken baseline must be of the packing its seed's runs start from here (checked on every
// rank, before any run, so that all of them stop alike).
void check_earlier_baselines(const std::vector<BenchResult>& earlier, const std::filesystem::path& work) {
  for (const BenchResult& e : earlier)
    if (const std::size_t n = packing_grains(work, e.variant.seed); n != e.grains)
      throw sim::InputError(fmt::format("--baselines: `{}` from the tables has {} grains, the packing of its seed here {}: "
                                        "the tables are of another scene",
                                        e.variant.name(), e.grains, n));
}

void run(const BenchOptions& o) {
  const std::string machine = o.machine.empty() ? host_name() : o.machine;
  // The name becomes part of a file name and of every CSV row.
  if (machine.empty() || machine.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") !=
                             std::string::npos || machine.front() == '.')
    throw sim::InputError(fmt::format("--machine '{}': use letters, digits, '.', '_' and '-' (not starting with '.')", machine));
  if (!o.combine.empty()) return combine(o, machine);

  BenchPlan base;
  if (o.scene.empty()) {
    base.scene_toml = bench_scene(o.quick);
    base.scene_origin = o.quick ? "quick bench scene" : "bench scene";
  } else {
    if (!std::filesystem::is_regular_file(o.scene))
      throw sim::InputError(fmt::format("--scene {}: no such scene file", o.scene));
    base.scene_toml = read_text(o.scene);
    base.scene_origin = o.scene;
    base.scene_dir = std::filesystem::absolute(o.scene).parent_path();
  }
  // Default rules: every rule for the single runs, the scene's own for an ensemble.
  std::vector<std::string> rules = o.rules;
  if (rules.empty()) {
    if (o.seeds > 0)
      rules = {std::string(sim::basal_rule_name(
          sim::load_scene_string(base.scene_toml, base.scene_origin, base.scene_dir, o.sets).basal.rule))};
    else
      rules.assign(sim::kBasalRuleNames.begin(), sim::kBasalRuleNames.end());
  }
  if (!o.rungs.empty() && o.compare != "dt") throw sim::InputError("--rung: only with --compare dt");
  const double dt = scene_dt(base, o.sets);
  BenchPlan plan = o.seeds > 0 ? bench_ensemble_plan(o.compare == "dt" ? BenchComparison::kDt : BenchComparison::kSkips,
                                                     o.seeds, o.first_seed, rules, dt, o.rungs)
                               : bench_plan(o.quick || !o.scene.empty(), rules, dt);
  plan.scene_toml = base.scene_toml;
  plan.scene_origin = base.scene_origin;
  plan.scene_dir = base.scene_dir;
  // Keys set here apply to every run (a key a variant sets itself is overridden too: the
  // later --set wins, as on the command line of simulate). Every variant's scene is checked
  // before anything is created, so a bad --set fails at once and leaves nothing behind.
  for (auto& v : plan.variants) {
    v.overrides.insert(v.overrides.end(), o.sets.begin(), o.sets.end());
    sim::load_scene_string(plan.scene_toml, plan.scene_origin, plan.scene_dir, v.overrides);
  }
  const std::vector<BenchVariant> planned = plan.variants;
  const std::vector<BenchResult> earlier = take_baselines(o, plan, dt);
  const std::filesystem::path out =
      o.output.empty() ? std::filesystem::path("bench") / "results" /
                             (machine + (o.quick ? "-quick" : "") + (o.seeds > 0 ? "-ensemble" : "") + ".csv")
                       : std::filesystem::path(o.output);
  if (o.finished && o.work_dir.empty())
    throw sim::InputError("--finished: give the --work-dir of the earlier attempt to summarise");
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  // The runs are shared by the processes of an MPI job (apps/work_queue.hpp), or run here.
  const std::unique_ptr<WorkQueue> queue = make_work_queue();
  if (queue->size() > 1 && o.work_dir.empty())
    throw sim::InputError("under mpirun, give --work-dir: a folder every rank sees (the default is this process's "
                          "own temporary folder)");
  // Absolute: the runs' grains.file names point into it, and a relative name would be taken
  // from the scene file's folder.
  const std::filesystem::path work = std::filesystem::absolute(
      o.work_dir.empty() ? std::filesystem::temp_directory_path() / fmt::format("chainscope-bench-{}", getpid())
                         : std::filesystem::path(o.work_dir));
  // A folder of an earlier attempt of this bench (killed, a time limit) is taken up where it
  // ended: finished runs are kept, killed ones resumed from their checkpoints.
  const std::filesystem::path plan_file = work / "bench_plan.txt";
  const std::string plan_text = plan_fingerprint(plan);
  const bool again = std::filesystem::exists(plan_file);
  if (again && sim::read_whole_file(plan_file) != plan_text)
    throw sim::InputError(fmt::format("--work-dir {}: holds the runs of another bench (its bench_plan.txt lists other "
                                      "runs); give an empty or new folder",
                                      work.string()));
  if (o.finished) {
    if (!again)
      throw sim::InputError(fmt::format("--finished: --work-dir {} holds no earlier attempt of this bench (no "
                                        "bench_plan.txt)",
                                        work.string()));
    if (queue->is_root()) summarise_finished(o, machine, out, plan, work, planned, earlier);
    return;
  }
  if (!again && std::filesystem::exists(work) && !std::filesystem::is_empty(work))
    throw sim::InputError(fmt::format("--work-dir {}: exists and is neither empty nor the folder of an earlier "
                                      "attempt of this bench",
                                      work.string()));
  queue->barrier();  // every rank has looked at the folder before any writes into it
  if (queue->is_root() && !again) {
    std::filesystem::create_directories(work);
    if (!sim::write_whole_file(plan_file, plan_text))
      throw sim::RuntimeFailure(fmt::format("bench: cannot write {}", plan_file.string()));
  }
  if (queue->is_root())
    fmt::print("chainscope bench: {} runs of the {} on {} process{} (work in {}{})\n", plan.variants.size(),
               plan.scene_origin, queue->size(), queue->size() == 1 ? "" : "es", work.string(),
               again ? ", an earlier attempt's: its finished runs are kept, killed ones resumed" : "");
  if (queue->is_root() && !o.baselines.empty())
    fmt::print("chainscope bench: {} of {} runs taken from the --baselines tables, not run again\n", earlier.size(),
               planned.size());
  std::fflush(stdout);
  write_packings(plan, work, *queue);
  check_earlier_baselines(earlier, work);
  std::vector<BenchResult> done = earlier;
  bool first = true;
  const auto ran = run_bench(plan, work, *queue, [&](const BenchResult& r) {
    if (first) print_header();
    first = false;
    done.push_back(r);
    print_row(r, baseline_of(r, done));
  });
  if (!queue->is_root()) return;
  write_results(o, machine, out, in_plan_order(planned, earlier, ran));
  const auto failed = std::count_if(ran.begin(), ran.end(), [](const BenchResult& r) { return r.failed(); });
  if (failed > 0)  // the tables are written; the work folder stays, with each failed run's files
    throw sim::RuntimeFailure(fmt::format("bench: {} of {} runs failed (the table's failure column; failed.txt in "
                                          "their folders of {}); the same command with --work-dir {} tries them again",
                                          failed, ran.size(), work.string(), work.string()));
  if (!o.keep) std::filesystem::remove_all(work);
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto opts = std::make_shared<BenchOptions>();
  auto* cmd = app.add_subcommand("bench", "Run time against error: the bench scene with every skip off, then each skip, "
                                           "thread counts and larger time steps");
  auto* quick = cmd->add_flag("--quick", opts->quick, "A short version (smaller cell, shorter path, fewer variants)");
  cmd->add_option("--scene", opts->scene,
                  "Bench this scene file instead of the built-in bench scene (it must give run.dt as a number; the "
                  "variants of --quick)")
      ->excludes(quick);
  cmd->add_option("--rule", opts->rules,
                  "basal.rule to run (coulomb, stop, creep); repeatable. Default: all three for single runs, the "
                  "scene's own for --seeds")
      ->check(CLI::IsMember({"coulomb", "stop", "creep"}));
  cmd->add_option("-o,--output", opts->output,
                  "CSV of the results (default bench/results/<machine>.csv; PNG or summary next to it); with --combine, "
                  "the summary");
  cmd->add_option("--machine", opts->machine, "Machine name for the file and the rows (default: the host name)");
  cmd->add_option("--work-dir", opts->work_dir, "Folder for the runs' files (default: a new temporary folder)");
  cmd->add_flag("--keep", opts->keep, "Keep the run files and reports of every variant");
  cmd->add_option("--set", opts->sets, "KEY=VALUE on top of every run's scene (e.g. speed.sleep_speed=5e-5); repeatable");
  auto* seeds = cmd->add_option("--seeds", opts->seeds,
                  "Ensemble: the reference and the default skips from each of N packings (grains.seed 1..N), paired; "
                  "reports the mean differences and their standard errors against the accuracy bars")
      ->check(CLI::Range(2, 1000));
  cmd->add_option("--first-seed", opts->first_seed,
                  "First packing of the ensemble (grains.seed K..K+N-1), to run disjoint ranges at once and combine them "
                  "(--combine)")
      ->check(CLI::Range(1, 1000000))
      ->needs(seeds);
  auto* compare = cmd->add_option("--compare", opts->compare,
                  "What the ensemble compares: skips (every skip off against the default skips) or dt (the scene's dt "
                  "against x2, x4 and auto, default skips)")
      ->check(CLI::IsMember({"skips", "dt"}))
      ->needs(seeds);
  cmd->add_option("--rung", opts->rungs,
                  "With --compare dt: a larger time step to run against the scene's (x2, x4, auto); repeatable. "
                  "Default: all three")
      ->check(CLI::IsMember({"x2", "x4", "auto"}))
      ->needs(compare);
  cmd->add_option("--combine", opts->combine,
                  "Summarise the run tables of earlier --seeds runs (disjoint seed ranges) together into -o SUMMARY.csv; "
                  "runs nothing")
      ->excludes(seeds)
      ->type_name("TABLE.csv");
  cmd->add_option("--baselines", opts->baselines,
                  "Take the baseline runs that these run tables of earlier --seeds runs hold (the same rule, seed, "
                  "--set and dt) instead of running them again: a rung added to an earlier ensemble costs its own "
                  "runs only. The tables must be of the same scene and build (a run is deterministic)")
      ->needs(seeds)
      ->type_name("TABLE.csv");
  cmd->add_flag("--finished", opts->finished,
                "Write the table (and summary) of the runs that an earlier, stopped attempt of the same bench finished "
                "in --work-dir, each with its baseline; runs nothing")
      ->excludes("--combine");
  cmd->callback([opts] { run(*opts); });
}

}  // namespace chainscope::apps
