#include "apps/resumable_run.hpp"

#include <fmt/core.h>

#include "sim/model/errors.hpp"

namespace chainscope::apps {

namespace {

// The run file that `part` becomes, with the checks that need only the names.
std::filesystem::path checked_run_file(const std::filesystem::path& part) {
  const std::filesystem::path out = sim::run_file_of_part(part);
  if (out.empty())
    throw sim::InputError(fmt::format("--resume {}: give the .part file that a run which did not finish left "
                                      "(RUN.h5.part)",
                                      part.string()));
  std::error_code ec;
  if (!std::filesystem::exists(part, ec) && std::filesystem::exists(out, ec))
    throw sim::InputError(fmt::format("--resume {}: no such file; the run finished into {}, there is nothing to continue",
                                      part.string(), out.string()));
  return out;
}

}  // namespace

ResumableRun::ResumableRun(const std::filesystem::path& part)
    : part_(part), run_file_(checked_run_file(part)), source_(part) {
  const std::string name = part.string();
  const sim::RunInfo& info = source_.info();
  if (source_.complete())
    throw sim::InputError(fmt::format("--resume {}: the run finished; there is nothing to continue", name));
  if (source_.stop_reason().rfind("blow-up", 0) == 0)
    throw sim::InputError(fmt::format("--resume {}: the run failed ({}); it would fail the same way again: change the "
                                      "scene and rerun it",
                                      name, source_.stop_reason()));
  const std::filesystem::path state = sim::run_state_path(run_file_);
  std::error_code ec;
  if (!std::filesystem::exists(state, ec))
    throw sim::InputError(fmt::format("--resume {}: no checkpoint beside it ({}): the run ended before its first one, "
                                      "output.checkpoint_interval = {} s of wall time after it began; delete {} and "
                                      "rerun the scene",
                                      name, state.string(), source_.scene().output.checkpoint_interval, name));
  state_ = std::make_unique<sim::RunStateFile>(state);
  const sim::RunCheckpoint& c = state_->checkpoint();
  if (info.run_id.empty() || c.run_id != info.run_id || c.scene_toml != info.scene_toml)
    throw sim::InputError(fmt::format("--resume {}: {} is the checkpoint of another run (run_id {}, this one {}); "
                                      "delete {} and rerun the scene",
                                      name, state.string(), c.run_id, info.run_id, name));
  if (c.chainscope_version != CHAINSCOPE_VERSION || info.chainscope_version != CHAINSCOPE_VERSION)
    throw sim::InputError(fmt::format("--resume {}: written by chainscope {}, this is {}; resume it with the "
                                      "chainscope that began it",
                                      name, info.chainscope_version, CHAINSCOPE_VERSION));
}

std::unique_ptr<sim::RunWriter> ResumableRun::writer(const sim::RunWriterOptions& options) const {
  return std::make_unique<sim::RunWriter>(run_file_, options, source_, checkpoint().rows);
}

std::unique_ptr<sim::Simulation> ResumableRun::simulation(int threads) const {
  auto simulation = std::make_unique<sim::Simulation>(scene(), checkpoint().scene_toml, threads);
  simulation->resume(state_->grains(), source_.info().dt, source_.info(),
                     [this](sim::World& w) { state_->restore(w); }, checkpoint().progress);
  return simulation;
}

}  // namespace chainscope::apps
