#include "apps/run_checkpoints.hpp"

#include <fmt/core.h>

#include <functional>

#include "sim/model/errors.hpp"
#include "sim/run_state.hpp"

namespace chainscope::apps {

RunCheckpoints::RunCheckpoints(sim::RunWriter& writer, sim::Simulation& simulation)
    : writer_(writer), simulation_(simulation), path_(sim::run_state_path(writer.final_path())) {}

void RunCheckpoints::attach(double interval) { simulation_.checkpoint_every(interval, std::ref(*this)); }

void RunCheckpoints::operator()(const sim::RunProgress& progress) {
  writer_.flush_pending();
  const sim::RunInfo& info = simulation_.info();
  const sim::RunCheckpoint c{info.run_id, info.scene_toml, CHAINSCOPE_VERSION, progress, writer_.rows()};
  try {
    sim::write_run_state(path_, c, simulation_.world());
  } catch (const sim::RuntimeFailure& e) {
    std::error_code ec;
    std::filesystem::remove(std::filesystem::path(path_.string() + ".tmp"), ec);
    if (!warned_)
      fmt::print(stderr, "chainscope: warning: {}; the run goes on, and --resume would continue it from {}\n", e.what(),
                 std::filesystem::exists(path_, ec) ? "the checkpoint before" : "nowhere (rerun it)");
    warned_ = true;
  }
}

void RunCheckpoints::remove() const {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace chainscope::apps
