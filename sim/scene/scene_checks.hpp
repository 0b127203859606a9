// Checks of a scene key against other keys (docs/scene.md, section 6), made once every key
// is read. Each returns the problem with the key's value, worded to follow "`key` = value",
// or "" when there is none. The schema (sim/scene/scene_schema.cpp) names the key each belongs to;
// material_problem is made for every key of kind MaterialName.
#pragma once
#include <string>

#include "sim/scene/scene.hpp"

namespace chainscope::sim {

// grains.material, intruder.material, walls.material: `name` is a built-in material or one of
// the scene's [materials.NAME] tables.
std::string material_problem(const Scene& scene, const std::string& name);

// grains.file: "" or an existing file (a relative name is taken from the scene's folder).
std::string grain_file_problem(const Scene& scene);

// intruder.start: with the intruder enabled, the whole intruder inside the side walls.
std::string intruder_start_problem(const Scene& scene);

// intruder.end: not intruder.start, and with the intruder enabled, the whole intruder inside
// the side walls.
std::string intruder_end_problem(const Scene& scene);

}  // namespace chainscope::sim
