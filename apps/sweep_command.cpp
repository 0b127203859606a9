// chainscope sweep SWEEP.toml [-o DIR] [--dry-run]: every run of a sweep file, longest
// first, on the processes of an MPI job (mpirun -n N chainscope sweep ..., or srun) or in
// this one process, skipping the runs a previous attempt finished; then DIR/summary.csv
// (apps/sweep_plan.hpp, apps/sweep_run.hpp, apps/sweep_summary.hpp; docs/sweep.md).
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "apps/commands.hpp"
#include "apps/sweep_plan.hpp"
#include "apps/sweep_run.hpp"
#include "apps/sweep_summary.hpp"
#include "apps/work_queue.hpp"
#include "sim/model/errors.hpp"

namespace chainscope::apps {

namespace {

struct SweepArgs {
  std::string file;
  std::string out_dir;  // default: the sweep file's name without its extension
  bool dry_run = false;
};

void run_sweep(const SweepArgs& a) {
  if (!std::filesystem::is_regular_file(a.file))
    throw sim::InputError(fmt::format("sweep file {}: no such file", a.file));
  // Every process reads and checks the same plan, so a bad file stops them all alike.
  const SweepPlan plan = load_sweep(a.file);
  const std::filesystem::path root = a.out_dir.empty() ? std::filesystem::path(a.file).stem() : std::filesystem::path(a.out_dir);
  if (std::filesystem::exists(root) && !std::filesystem::is_directory(root))
    throw sim::InputError(fmt::format("-o {}: is a file; give a folder for the sweep", root.string()));
  std::vector<std::size_t> pending;
  for (const std::size_t i : longest_first(plan))
    if (!sweep_run_finished(root / plan.runs[i].folder, plan.runs[i].scene_toml)) pending.push_back(i);

  if (a.dry_run) {
    fmt::print("sweep {}: {} cases x {} seeds; {} finished, {} to run, longest first:\n", a.file, plan.cases.size(),
               plan.seeds, plan.runs.size() - pending.size(), pending.size());
    for (const std::size_t i : pending)
      fmt::print("  {:<50} {:.3g} grain-steps\n", plan.runs[i].folder.string(), plan.runs[i].cost);
    return;
  }
  const std::unique_ptr<WorkQueue> queue = make_work_queue();
  if (queue->is_root())
    fmt::print("sweep {}: {} cases x {} seeds = {} runs in {}; {} finished (skipped), {} to run on {} process{}\n",
               a.file, plan.cases.size(), plan.seeds, plan.runs.size(), root.string(), plan.runs.size() - pending.size(),
               pending.size(), queue->size(), queue->size() == 1 ? "" : "es");
  std::fflush(stdout);
  const std::vector<std::string> failures = queue->run(
      pending, [&](std::size_t i) { return run_sweep_run(plan, plan.runs[i], root, queue->rank()); });
  if (!queue->is_root()) return;
  const std::filesystem::path summary = write_sweep_summary(plan, root);
  fmt::print("summary: {}\n", summary.string());
  std::size_t failed = 0;
  for (const auto& f : failures) failed += f.empty() ? 0 : 1;
  if (failed > 0)
    throw sim::RuntimeFailure(fmt::format("{} of {} runs failed (see failed.txt in their folders; the summary counts "
                                          "the finished ones; running the sweep again retries them)",
                                          failed, pending.size()));
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand(
      "sweep", "Every run of a sweep file (cases x seeds), longest first, on an MPI job's processes or in this one; "
               "finished runs are skipped; writes DIR/<case>/seed-<k>/ and DIR/summary.csv");
  cmd->add_option("sweep", a->file, "Sweep file (TOML, docs/sweep.md)")->required();
  cmd->add_option("-o,--output", a->out_dir, "Output folder (default: the sweep file's name without .toml)");
  cmd->add_flag("--dry-run", a->dry_run, "Print the runs still to do, longest first, and run nothing");
  cmd->callback([a] { run_sweep(*a); });
}

}  // namespace chainscope::apps
