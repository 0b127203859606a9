#include "apps/sweep_run.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "sim/io/csv_table.hpp"
#include "sim/io/csv_writer.hpp"
#include "apps/reported_run.hpp"
#include "apps/run_warnings.hpp"
#include "sim/model/errors.hpp"
#include "sim/run_state.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/simulation.hpp"
#include "sim/io/whole_file.hpp"

namespace chainscope::apps {

namespace {

namespace fs = std::filesystem;

constexpr const char* kMetrics = "metrics.csv";
constexpr const char* kScene = "scene.toml";  // the run's resolved scene, written first


// Simulates with the three reports in-situ and returns the summary of the run.
sim::RunSummary simulate(const SweepPlan& plan, const SweepRun& run, const fs::path& dir) {
  const sim::Scene scene = sim::load_scene_string(plan.scene_toml, plan.scene_origin, plan.scene_dir, run.overrides);
  sim::Simulation simulation(scene, sim::scene_to_toml(scene), plan.threads);
  simulation.prepare();
  warn_before_run(scene, simulation);
  return run_with_reports(simulation, scene, dir, true);
}

}  // namespace

bool sweep_run_finished(const fs::path& folder, const std::string& scene_toml) {
  if (!fs::exists(folder / kMetrics)) return false;
  if (sim::read_whole_file(folder / kScene) != scene_toml)
    throw sim::InputError(fmt::format("{} holds a finished run of another scene than the sweep file now gives (see its "
                                      "{}); write this sweep to another folder with -o, or move that one away",
                                      folder.string(), kScene));
  return true;
}

bool resumable_attempt(const fs::path& folder, const std::string& scene_toml) {
  std::error_code ec;
  return fs::exists(folder / "run.h5.part", ec) && fs::exists(sim::run_state_path(folder / "run.h5"), ec) &&
         sim::read_whole_file(folder / kScene) == scene_toml;
}

void clear_for_resume(const fs::path& folder) {
  const std::vector<fs::path> kept{folder / kScene, folder / "run.h5.part", sim::run_state_path(folder / "run.h5")};
  std::error_code ec;
  std::vector<fs::path> gone;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (std::find(kept.begin(), kept.end(), entry.path()) == kept.end()) gone.push_back(entry.path());
  for (const auto& p : gone) fs::remove_all(p, ec);
}

void prepare_run_folder(const fs::path& folder) {
  std::error_code ec;
  fs::remove_all(folder, ec);
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder))
    throw sim::InputError(fmt::format("cannot create the run folder {}{}", folder.string(), ec ? ": " + ec.message() : ""));
}

std::string run_sweep_run(const SweepPlan& plan, const SweepRun& run, const fs::path& root, int rank) {
  const fs::path dir = root / run.folder;
  const auto start = std::chrono::steady_clock::now();
  try {
    std::optional<sim::RunSummary> resumed;
    if (resumable_attempt(dir, run.scene_toml)) {
      try {
        clear_for_resume(dir);
        resumed = resume_with_reports(dir, plan.threads, true);
        fmt::print("sweep: rank {}: {} resumed from its checkpoint\n", rank, run.folder.string());
      } catch (const sim::InputError& e) {
        fmt::print(stderr, "sweep: rank {}: {} cannot be resumed ({}); it runs again from the start\n", rank,
                   run.folder.string(), e.what());
      }
    }
    if (!resumed) {
      prepare_run_folder(dir);
      if (!sim::write_whole_file(dir / kScene, run.scene_toml))
        throw sim::InputError(fmt::format("cannot write {}", (dir / kScene).string()));
    }
    const sim::RunSummary summary = resumed ? *resumed : simulate(plan, run, dir);
    const RunMetrics m = read_run_metrics(dir);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    {
      sim::CsvWriter w(dir / "metrics.csv.part", {"observable", "value", "stderr"});
      for (const auto& [name, v] : named_metrics(m)) w.row(name, v.value, v.stderr_);
      w.row("wall_seconds", seconds, "");
      w.row("grains", summary.grains, "");
      w.row("steps", summary.steps, "");
      w.row("rank", rank, "");
    }
    fs::rename(dir / "metrics.csv.part", dir / kMetrics);
    fmt::print("sweep: rank {}: {} done in {:.1f} s\n", rank, run.folder.string(), seconds);
    std::fflush(stdout);
    return {};
  } catch (const std::exception& e) {
    const std::string message = fmt::format("{}: {}", run.folder.string(), e.what());
    sim::write_whole_file(dir / "failed.txt", message + "\n");
    fmt::print(stderr, "sweep: rank {}: {} failed: {}\n", rank, run.folder.string(), e.what());
    std::fflush(stderr);
    return message;
  }
}

std::vector<std::pair<std::string, Measured>> read_metrics_file(const fs::path& folder) {
  const fs::path path = folder / kMetrics;
  const sim::CsvTable t = sim::read_csv_table(path);
  std::vector<std::pair<std::string, Measured>> named = named_metrics(RunMetrics{});
  for (auto& [name, v] : named) {
    std::size_t r = 0;
    while (r < t.rows.size() && t.rows[r].at("observable") != name) ++r;
    if (r == t.rows.size()) throw sim::InputError(fmt::format("{}: no row for {}", path.string(), name));
    v = {sim::csv_number(t.rows[r], "value", path, r + 2), sim::csv_number(t.rows[r], "stderr", path, r + 2)};
  }
  return named;
}

}  // namespace chainscope::apps
