// The resolved scene as TOML text (docs/scene.md, section 1): what `chainscope scene` prints
// and the run file stores. Every key of the schema (sim/scene/scene_schema.hpp) with its value in
// force and its comment.
#pragma once
#include <string>

#include "sim/scene/scene.hpp"

namespace chainscope::sim {

// The resolved scene as TOML text; loading it back gives the same Scene.
std::string scene_to_toml(const Scene& scene);

}  // namespace chainscope::sim
