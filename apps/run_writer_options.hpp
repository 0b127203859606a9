// The run writer's options as every command that writes a run file sets them: the scene's
// output switches, and /contacts/network by the analyses' default rule (graph/network.hpp:
// f_n above the frame's mean f_n is bearing).
#pragma once
#include "sim/io/run_writer.hpp"
#include "sim/scene/scene.hpp"

namespace chainscope::apps {

sim::RunWriterOptions run_writer_options(const sim::Scene& scene);

}  // namespace chainscope::apps
