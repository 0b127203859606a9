// The facts of a scene the analyses use (sim/model/run_info.hpp, RunGeometry), taken from
// it when a run begins and when a run file's stored scene is read.
#pragma once
#include "sim/model/run_info.hpp"
#include "sim/scene/scene.hpp"

namespace chainscope::sim {

RunGeometry run_geometry(const Scene& scene);

}  // namespace chainscope::sim
