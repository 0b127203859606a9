// chainscope bench [--quick] [--seeds N [--first-seed K]] [--set KEY=VALUE ...] [-o bench/results/<machine>.csv] [--work-dir DIR] [--keep]
#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "apps/bench_suite.hpp"
#include "apps/commands.hpp"
#include "apps/plot.hpp"
#include "apps/report_csv.hpp"
#include "sim/errors.hpp"
#include "sim/scene_loader.hpp"

namespace chainscope::apps {

namespace {

struct BenchOptions {
  bool quick = false;
  std::string output;  // default bench/results/<machine>.csv
  std::string machine;
  std::string work_dir;
  bool keep = false;
  int seeds = 0;  // > 0: the ensemble plan
  int first_seed = 1;
  std::vector<std::string> sets;  // KEY=VALUE on top of every variant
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
  fmt::print("{:<22} {:>3} {:>9} {:>8} {:>7} {:>6} {:>6} {:>9} {:>7} {:>6} {:>6} {:>6} {:>7} {:>6} {:>6} {:>6} {:>6}\n",
             "variant", "thr", "dt (s)", "wall (s)", "ns/g-s", "awake", "rebld", "<F_D> N", "err %", "/se", "<Z>",
             "/se", "<rho>", "/se", "L/d_g", "/se", "brk");
}

void print_row(const BenchResult& r, const BenchResult& ref) {
  const Error ef = error_of(r.drag, ref.drag), ez = error_of(r.z, ref.z), er = error_of(r.rho, ref.rho),
              el = error_of(r.length, ref.length);
  fmt::print("{:<22} {:>3} {:>9.3g} {:>8.1f} {:>7.2f} {:>6.3f} {:>6} {:>9.4g} {:>+7.2f} {:>6.2f} {:>6.3f} {:>6.2f} {:>7.4f} "
             "{:>6.2f} {:>6.2f} {:>6.2f} {:>6.0f}\n",
             r.variant.name, r.variant.threads, r.dt, r.wall_seconds, r.ns_per_grain_step, r.awake_fraction, r.rebuilds,
             r.drag.value, 100.0 * ef.abs / ref.drag.value, ef.sigmas, r.z.value, ez.sigmas, r.rho.value, er.sigmas,
             r.length.value, el.sigmas, r.breaks.value);
  std::fflush(stdout);
}

// `group`: rows are read against the first row of their group of this many (0: one group).
void write_csv(const std::filesystem::path& path, const std::string& machine, const std::vector<BenchResult>& rs,
               std::size_t group) {
  CsvWriter w(path, {"machine", "variant", "threads", "overrides", "dt", "grains", "steps", "wall_seconds",
                     "ns_per_grain_step", "awake_fraction", "rebuilds", "drag_mean", "drag_stderr", "drag_error",
                     "drag_error_rel", "drag_error_sigmas", "z_mean", "z_stderr", "z_error", "z_error_sigmas", "rho_mean",
                     "rho_stderr", "rho_error", "rho_error_sigmas", "length_over_dg", "length_stderr", "length_error",
                     "length_error_sigmas", "breaks", "breaks_error", "breaks_error_sigmas", "seed"});
  for (std::size_t k = 0; k < rs.size(); ++k) {
    const BenchResult& r = rs[k];
    const BenchResult& ref = group > 0 ? rs[k / group * group] : rs.front();
    std::string sets;
    for (const auto& s : r.variant.overrides) sets += (sets.empty() ? "" : " ") + s;
    const Error ef = error_of(r.drag, ref.drag), ez = error_of(r.z, ref.z), er = error_of(r.rho, ref.rho),
                el = error_of(r.length, ref.length), eb = error_of(r.breaks, ref.breaks);
    w.row(machine, r.variant.name, r.variant.threads, sets, r.dt, r.grains, r.steps, r.wall_seconds,
          r.ns_per_grain_step, r.awake_fraction, r.rebuilds, r.drag.value, r.drag.stderr_, ef.abs, ef.abs / ref.drag.value,
          ef.sigmas, r.z.value, r.z.stderr_, ez.abs, ez.sigmas, r.rho.value, r.rho.stderr_, er.abs, er.sigmas,
          r.length.value, r.length.stderr_, el.abs, el.sigmas, r.breaks.value, eb.abs, eb.sigmas, r.variant.seed);
  }
}

// Run time against error: one panel per observable, |error| in reference standard errors.
void draw(const std::filesystem::path& path, const std::vector<BenchResult>& rs) {
  plot::Figure fig(2, 2, 1200, 900);
  fig.title = "chainscope bench: wall time against error (reference: every skip off, study dt)";
  const BenchResult& ref = rs.front();
  const auto panel = [&](int row, int col, const char* title, auto measured) {
    auto& ax = fig.panel(row, col);
    ax.title = title;
    ax.xlabel = "wall time (s)";
    ax.ylabel = "|error| / reference stderr";
    ax.ymin = 0.0;
    std::size_t colour = 0;
    for (const auto& r : rs) {
      const Error e = error_of(measured(r), measured(ref));
      auto& l = ax.add_line(fmt::format("{} ({} thr)", r.variant.name, r.variant.threads), {r.wall_seconds},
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

// The ensemble summary: paired differences (skips - reference over seeds) against the
// accuracy bars (docs/performance.md, section 2.3): <F_D> within 2 % or one standard error
// of the reference mean, whichever is larger; <Z> and <rho> within 0.01.
void summarise_ensemble(const std::filesystem::path& path, const std::string& machine, const std::vector<BenchResult>& rs) {
  struct Observable {
    const char* name;
    Measured BenchResult::*field;
  };
  const Observable observables[] = {{"drag", &BenchResult::drag},   {"z", &BenchResult::z},
                                    {"rho", &BenchResult::rho},     {"length_over_dg", &BenchResult::length},
                                    {"breaks", &BenchResult::breaks}};
  CsvWriter w(path, {"machine", "observable", "pairs", "reference_mean", "reference_stderr", "skips_mean", "skips_stderr",
                     "difference", "difference_stderr", "bar", "within_bar"});
  fmt::print("\nensemble of {} seeds, paired (all skips - reference, same packing):\n", rs.size() / 2);
  fmt::print("{:<15} {:>11} {:>9} {:>11} {:>9} {:>11} {:>9} {:>9} {:>6}\n", "observable", "reference", "se", "all skips", "se",
             "difference", "se", "bar", "within");
  for (const Observable& o : observables) {
    std::vector<double> ref, var;
    for (std::size_t k = 0; k + 1 < rs.size(); k += 2) {
      ref.push_back((rs[k].*o.field).value);
      var.push_back((rs[k + 1].*o.field).value);
    }
    const PairedComparison c = compare_paired(ref, var);
    const std::string name = o.name;
    double bar = std::nan("");
    if (name == "drag") bar = std::max(0.02 * std::fabs(c.reference.value), c.reference.stderr_);
    if (name == "z" || name == "rho") bar = 0.01;
    const bool judged = std::isfinite(bar);
    const bool within = judged && std::fabs(c.difference.value) < bar;
    fmt::print("{:<15} {:>11.5g} {:>9.3g} {:>11.5g} {:>9.3g} {:>+11.4g} {:>9.3g} {:>9.3g} {:>6}\n", name, c.reference.value,
               c.reference.stderr_, c.variant.value, c.variant.stderr_, c.difference.value, c.difference.stderr_, bar,
               judged ? (within ? "yes" : "NO") : "-");
    w.row(machine, name, c.pairs, c.reference.value, c.reference.stderr_, c.variant.value, c.variant.stderr_,
          c.difference.value, c.difference.stderr_, bar, judged ? (within ? "yes" : "no") : "");
  }
}

void run(const BenchOptions& o) {
  BenchPlan plan = o.seeds > 0 ? bench_ensemble_plan(o.quick, o.seeds, o.first_seed) : bench_plan(o.quick);
  // Keys set here apply to every run (a key a variant sets itself is overridden too: the
  // later --set wins, as on the command line of simulate). Every variant's scene is checked
  // before anything is created, so a bad --set fails at once and leaves nothing behind.
  for (auto& v : plan.variants) {
    v.overrides.insert(v.overrides.end(), o.sets.begin(), o.sets.end());
    sim::load_scene_string(plan.scene_toml, "bench scene", {}, v.overrides);
  }
  const std::string machine = o.machine.empty() ? host_name() : o.machine;
  // The name becomes part of a file name and of every CSV row.
  if (machine.empty() || machine.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") !=
                             std::string::npos || machine.front() == '.')
    throw sim::InputError(fmt::format("--machine '{}': use letters, digits, '.', '_' and '-' (not starting with '.')", machine));
  const std::filesystem::path out =
      o.output.empty() ? std::filesystem::path("bench") / "results" /
                             (machine + (o.quick ? "-quick" : "") + (o.seeds > 0 ? "-ensemble" : "") + ".csv")
                       : std::filesystem::path(o.output);
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
  const std::filesystem::path work =
      o.work_dir.empty() ? std::filesystem::temp_directory_path() / fmt::format("chainscope-bench-{}", getpid())
                         : std::filesystem::path(o.work_dir);
  if (std::filesystem::exists(work) && !std::filesystem::is_empty(work))
    throw sim::InputError(fmt::format("--work-dir {}: exists and is not empty", work.string()));
  fmt::print("chainscope bench{}: {} runs of the bench scene (base physics; work in {})\n", o.quick ? " --quick" : "",
             plan.variants.size(), work.string());
  print_header();
  std::vector<BenchResult> done;
  const auto results = run_bench(plan, work, [&](const BenchResult& r) {
    done.push_back(r);
    // In the ensemble each seed's rows are read against that seed's reference.
    print_row(r, o.seeds > 0 ? done[(done.size() - 1) / 2 * 2] : done.front());
  });
  fmt::print("grains {}, steps {} (reference); errors against the reference, '/se' in its standard errors\n",
             results.front().grains, results.front().steps);
  if (o.seeds > 0) {
    write_csv(out, machine, results, 2);
    std::filesystem::path summary = out;
    summary.replace_filename(out.stem().string() + "-summary.csv");
    summarise_ensemble(summary, machine, results);
    fmt::print("runs: {}\nsummary: {}\n", out.string(), summary.string());
  } else {
    write_csv(out, machine, results, 0);
    std::filesystem::path png = out;
    png.replace_extension(".png");
    draw(png, results);
    fmt::print("results: {}\nfigure: {}\n", out.string(), png.string());
  }
  if (!o.keep) std::filesystem::remove_all(work);
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto opts = std::make_shared<BenchOptions>();
  auto* cmd = app.add_subcommand("bench", "Run time against error: the bench scene with every skip off, then each skip, "
                                           "thread counts and larger time steps");
  cmd->add_flag("--quick", opts->quick, "A short version (about 3 minutes: smaller cell, shorter path, fewer variants)");
  cmd->add_option("-o,--output", opts->output, "CSV of the results (default bench/results/<machine>.csv; PNG next to it)");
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
                  "(bench/combine_ensembles.py)")
      ->check(CLI::Range(1, 1000000))
      ->needs(seeds);
  cmd->callback([opts] { run(*opts); });
}

}  // namespace chainscope::apps
