// What is worth a warning before a prepared run steps (docs/cli.md, section 2), for
// `simulate` and each run of `sweep`: on stderr; the run goes on.
#pragma once
#include "sim/scene/scene.hpp"
#include "sim/simulation.hpp"

namespace chainscope::apps {

// A time step above kDtWarnFraction of the smallest Rayleigh time; a frame interval below
// the time step; frames that will take more than 20 GB.
void warn_before_run(const sim::Scene& scene, const sim::Simulation& simulation);

}  // namespace chainscope::apps
