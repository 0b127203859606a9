// chainscope simulate [SCENE.toml] [-o run.h5] [--set KEY=VALUE]... [--threads N]
// chainscope simulate --resume RUN.h5.part [--threads N]
#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>

#include "apps/chains_report.hpp"
#include "apps/commands.hpp"
#include "apps/output_file_check.hpp"
#include "apps/report_drag.hpp"
#include "apps/report_fabric.hpp"
#include "apps/resumable_run.hpp"
#include "apps/run_checkpoints.hpp"
#include "apps/run_warnings.hpp"
#include "demo_scene.hpp"
#include "apps/progress_line.hpp"
#include "apps/run_writer_options.hpp"
#include "apps/stop_on_signals.hpp"
#include "sim/model/errors.hpp"
#include "sim/io/run_writer.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/simulation.hpp"
#include "sim/time_step.hpp"
#include "sim/io/xdmf_writer.hpp"

namespace chainscope::apps {

namespace {

struct SimulateOptions {
  std::string scene_file;
  std::string output = "run.h5";
  std::vector<std::string> overrides;
  int threads = -1;
  bool threads_given = false;  // --threads on the command line
  std::vector<std::string> analyze;  // in-situ analyses: fabric, drag, chains
  std::string report_dir = ".";
  std::string resume;   // --resume: the `.part` of the run to continue
  bool output_given = false;
};

// In-situ analyses, the same consumers `fabric`, `drag` and `track-chains` run offline.
std::vector<std::unique_ptr<sim::EventSink>> make_analyses(const SimulateOptions& o) {
  std::vector<std::unique_ptr<sim::EventSink>> sinks;
  for (const std::string& name : o.analyze) {
    if (name == "fabric")
      sinks.push_back(make_fabric_report(FabricOptions{}, o.report_dir));
    else if (name == "drag")
      sinks.push_back(make_drag_report(DragOptions{}, o.report_dir));
    else if (name == "chains")
      sinks.push_back(make_chain_report(ChainReportOptions{}, o.report_dir));
    else
      throw sim::InputError(fmt::format("--analyze {}: unknown analysis; allowed: fabric, drag, chains", name));
  }
  return sinks;
}

// The run file, its `.part` and the final file written beside it must not be the scene
// file or the grain file.
void check_run_output(const std::filesystem::path& out, const std::string& scene_file, const sim::Scene& scene) {
  std::vector<InputFile> inputs;
  if (!scene_file.empty()) inputs.push_back({scene_file, "the scene file"});
  if (!scene.grains.file.empty()) inputs.push_back({sim::resolve_grain_file(scene), "the grain file (grains.file)"});
  check_output_file("-o", out, inputs);
  for (const char* suffix : {".part", ".part.final"})
    check_output_file("-o", std::filesystem::path(out.string() + suffix), inputs);
}

// A team larger than the cores waits on its slowest thread at every barrier of a step
// (docs/performance.md, section 5.1), so --threads stops at the processors there are.
void check_thread_count(int threads) {
  const int processors = omp_get_num_procs();
  if (threads < 0 || threads > processors)
    throw sim::InputError(fmt::format("--threads {}: allowed 0 (OMP_NUM_THREADS if set, else every processor) to {}, the "
                                      "processors of this machine",
                                      threads, processors));
}

// The lines that say what will run: the scene, the packing or grain file, the
// relaxation, the time step (with a warning above kDtWarnFraction of t_R).
void print_plan(const SimulateOptions& o, const sim::Scene& scene, const sim::PrepareSummary& prep,
                const sim::Simulation& simulation) {
  const auto& info = simulation.info();
  fmt::print("scene: {}\n", o.scene_file.empty() ? "built-in demo" : o.scene_file);
  if (prep.packed)
    fmt::print("packing: {} small + {} large grains, phi = {:.4f}, largest overlap {:.2g} r_small, {:.1f} s\n",
               prep.packing.counts.small, prep.packing.counts.large, prep.packing.counts.packing_fraction,
               prep.packing.max_overlap, prep.packing_seconds);
  else
    fmt::print("grains: {} from {}\n", info.bodies.grain_count(), scene.grains.file);
  if (prep.packed && scene.run.relax_time > 0)
    fmt::print("relaxation: {:.4f} s simulated in {} steps ({:.1f} s), {}\n", prep.relax_time, prep.relax_steps,
               prep.relax_seconds, prep.at_rest ? "all grains at rest" : "stopped at run.relax_time");
  const bool limited = !scene.run.dt && scene.run.dt_rule_limit && info.dt == sim::vouched_time_step(scene);
  const char* chosen = scene.run.dt ? ""
                       : limited    ? " (auto: the largest the dt ladder vouches for under this basal rule, "
                                      "docs/physics.md, section 7)"
                                    : " (auto: the stability choice, run.dt_safety times the smallest Rayleigh time)";
  fmt::print("time step: {:.4g} s{} (smallest Rayleigh time {:.4g} s); {} steps, {} threads\n", info.dt, chosen,
             simulation.rayleigh_time(), simulation.total_steps(), simulation.threads());
  warn_before_run(scene, simulation);
}

void print_summary(const sim::RunSummary& s, const sim::RunInfo& info, const sim::Scene& scene,
                   const std::filesystem::path& out) {
  fmt::print("done: {} grains, {} steps, {} frames, {:.1f} s wall, {:.1f} ns per grain-step, {} neighbour builds\n",
             s.grains, s.steps, s.frames, s.wall_seconds, s.ns_per_grain_step, s.neighbour_builds);
  fmt::print("mean drag |F_D| = {:.4g} N (intruder floor friction {:.4g} N, not included); held fraction {:.3f}\n",
             s.mean_drag, info.intruder_floor_friction, s.mean_held_fraction);
  // The cost of one integrated grain: the stepping time over the awake grain-steps.
  const double awake_ns = s.awake_fraction > 0.0 ? s.ns_per_grain_step / s.awake_fraction : 0.0;
  fmt::print("awake fraction {:.3f} ({} wake-ups{}), {:.1f} ns per awake grain-step\n", s.awake_fraction, s.wakes,
             scene.speed.sleep ? "" : "; sleeping off", awake_ns);
  // What a step did, on average over the steps of this process.
  const auto per_step = [&](std::int64_t n) {
    return static_cast<double>(n) / static_cast<double>(std::max<std::int64_t>(1, s.work.steps));
  };
  fmt::print("per step: {:.0f} grains finished, {:.0f} grain pairs tested, {:.0f} contacts evaluated\n",
             per_step(s.work.grains_finished), per_step(s.work.pairs_tested), per_step(s.work.contacts_evaluated));
  if (s.walked_steps > 0)
    fmt::print("{} steps ({:.1f} %) over every grain with some asleep (speed.walk_all)\n", s.walked_steps,
               100.0 * static_cast<double>(s.walked_steps) / static_cast<double>(std::max<std::int64_t>(1, s.steps)));
  if (!scene.speed.frame_skip)
    fmt::print("frame skip off: {} frames built on steps without a due frame and dropped ({} contacts in them)\n",
               s.idle_frames, s.idle_frame_contacts);
  fmt::print("memory: {:.0f} bytes per grain (simulator state)\n",
             static_cast<double>(s.memory_bytes) / static_cast<double>(std::max<std::size_t>(1, s.grains)));
  fmt::print("run file: {}\n", out.string());
  if (std::filesystem::exists(sim::xdmf_path(out))) fmt::print("ParaView: {}\n", sim::xdmf_path(out).string());
}

// Runs a prepared (or resumed) simulation into the writer and the analyses, with
// checkpoints, and prints the summary. `prepare` is called first, inside the same error
// handling (it may be stopped by a signal).
void execute(sim::Simulation& simulation, sim::RunWriter& writer, std::vector<std::unique_ptr<sim::EventSink>>& analyses,
             const sim::Scene& scene, ProgressLine& progress, const std::function<void()>& prepare) {
  RunCheckpoints checkpoints(writer, simulation);
  checkpoints.attach(scene.output.checkpoint_interval);
  sim::RunSummary summary;
  const std::string part = writer.part_path().string();
  try {
    prepare();
    sim::EventBus bus;
    bus.subscribe(writer);
    for (auto& sink : analyses) bus.subscribe(*sink);
    summary = simulation.run(bus, progress.callback());
  } catch (const sim::Stopped& e) {
    progress.clear();
    writer.close_unfinished(e.what());
    // Stopped before the run began, the writer removes its empty `.part`.
    std::error_code ec;
    if (!std::filesystem::exists(writer.part_path(), ec))
      throw sim::Stopped(e.signal(), fmt::format("{}; nothing was written", e.what()));
    throw sim::Stopped(e.signal(), fmt::format("{}; {} holds every frame up to then and opens with any HDF5 reader "
                                               "(chainscope info {}); `chainscope simulate --resume {}` continues it",
                                               e.what(), part, part, part));
  } catch (const std::exception& e) {
    progress.clear();
    writer.close_unfinished(e.what());
    throw;
  }
  progress.clear();
  checkpoints.remove();  // the run is whole: nothing to resume
  if (!writer.warning().empty()) fmt::print(stderr, "chainscope: warning: {}\n", writer.warning());
  print_summary(summary, simulation.info(), scene, writer.final_path());
  // The run file is complete; an in-situ chain report that could not be written is the
  // run's failure, as it is for track-chains.
  for (const auto& sink : analyses)
    if (const auto* chains = dynamic_cast<const ChainReport*>(sink.get()); chains && !chains->totals().error.empty())
      throw sim::RuntimeFailure("chain report: " + chains->totals().error);
}

void run_simulate(const SimulateOptions& o) {
  sim::Scene scene = o.scene_file.empty()
                         ? sim::load_scene_string(kDemoSceneToml, "built-in demo scene", {}, o.overrides)
                         : sim::load_scene_file(o.scene_file, o.overrides);
  if (o.threads_given) {
    check_thread_count(o.threads);
    scene.run.threads = o.threads;
  }
  const std::filesystem::path out = o.output;
  check_run_output(out, o.scene_file, scene);
  // Created (and locked) before any work, so a second writer or a bad name is refused at once.
  sim::RunWriter writer(out, run_writer_options(scene));
  // A checkpoint of an earlier run of this name would not be this run's.
  std::error_code ec;
  std::filesystem::remove(sim::run_state_path(out), ec);

  if (!o.analyze.empty() && !std::filesystem::is_directory(o.report_dir))
    throw sim::InputError(fmt::format("--report-dir {}: folder does not exist", o.report_dir));
  auto analyses = make_analyses(o);
  sim::StopRequest stop;
  const StopOnSignals on_signals(stop);
  ProgressLine progress;
  sim::Simulation simulation(scene, sim::scene_to_toml(scene), scene.run.threads);
  simulation.stop_on(&stop);
  execute(simulation, writer, analyses, scene, progress, [&] {
    const sim::PrepareSummary prep = simulation.prepare(progress.callback());
    progress.clear();
    print_plan(o, scene, prep, simulation);
  });
}

// Continues a run from the last checkpoint of its `.part` (docs/run_file.md, section 6).
void resume_simulate(const SimulateOptions& o) {
  if (!o.scene_file.empty() || !o.overrides.empty() || o.output_given)
    throw sim::InputError(fmt::format("--resume {}: the run goes on as it began, into the same file; give no scene "
                                      "file, --set or -o",
                                      o.resume));
  if (!o.analyze.empty())
    throw sim::InputError(fmt::format("--resume {}: --analyze needs the whole run; run fabric, drag or track-chains "
                                      "on the finished run file",
                                      o.resume));
  const ResumableRun resumable(o.resume);
  sim::Scene scene = resumable.scene();
  if (o.threads_given) {
    check_thread_count(o.threads);
    scene.run.threads = o.threads;
  }
  const auto writer = resumable.writer(run_writer_options(scene));
  std::vector<std::unique_ptr<sim::EventSink>> analyses;
  sim::StopRequest stop;
  const StopOnSignals on_signals(stop);
  ProgressLine progress;
  const auto simulation = resumable.simulation(scene.run.threads);
  simulation->stop_on(&stop);
  fmt::print("resuming: {} at step {} of {} (t = {:.6g} s), {} frames kept; {} threads\n", o.resume, resumable.step(),
             simulation->total_steps(), static_cast<double>(resumable.step()) * simulation->info().dt,
             resumable.checkpoint().progress.frames, simulation->threads());
  execute(*simulation, *writer, analyses, scene, progress, [] {});
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "Run the DEM simulation of a scene and write the HDF5 run file");
  cmd->add_option("scene", opts->scene_file, "Scene file (TOML); without it, the built-in demo scene runs");
  cmd->add_option("-o,--output", opts->output, "Run file to write (written as OUT.part, renamed when the run ends)")
      ->capture_default_str()
      ->each([opts](const std::string&) { opts->output_given = true; });
  cmd->add_option("--resume", opts->resume,
                  "Continue the run that left RUN.h5.part (killed, stopped or out of disk) from its last checkpoint "
                  "(RUN.h5.state)");
  cmd->add_option("--set", opts->overrides, "Override a scene key, e.g. --set basal.scale=0.1 (repeatable)");
  cmd->add_option("--threads", opts->threads,
                  "OpenMP threads, 0 to the processors of this machine (0: OMP_NUM_THREADS if set, else every "
                  "processor; results do not depend on it)")
      ->each([opts](const std::string&) { opts->threads_given = true; });
  cmd->add_option("--analyze", opts->analyze,
                  "Run analyses in-situ, comma-separated: fabric, drag, chains (same output as the offline commands)")
      ->delimiter(',');
  cmd->add_option("--report-dir", opts->report_dir, "Folder of the in-situ reports (DIR/fabric, DIR/drag, DIR/chains)")
      ->capture_default_str();
  cmd->callback([opts] { opts->resume.empty() ? run_simulate(*opts) : resume_simulate(*opts); });
}

}  // namespace chainscope::apps
