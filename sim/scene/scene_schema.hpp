// The scene schema (docs/scene.md, section 2): every table and every key of the scene file,
// in file order, each key with its kind (member, default, allowed values), unit and help.
// Scene's defaults, the loader's checks and messages, `chainscope scene` and the key table
// of docs/scene.md all come from here. A new key is a member of Scene (sim/scene/scene.hpp) and
// one row in scene_keys() (sim/scene/scene_schema.cpp).
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scene/material.hpp"
#include "sim/scene/scene_key.hpp"

namespace chainscope::sim {

// A table of the scene file: a section ("cell") or a table inside one ("contacts.grain_grain",
// printed inline). Its keys are the rows of scene_keys() under its name; "materials.NAME"
// stands for every [materials.NAME] table.
struct SceneTable {
  std::string_view name;
  std::string_view comment = {};  // the TOML comment `chainscope scene` prints after [name]
};

// A material the Scene defines by default. A [materials.NAME] table for one of them may give
// any subset of the fields; a new name must give all of them.
struct BuiltinMaterial {
  std::string_view name;
  Material value;
};

// The sections in file order, each followed by the tables inside it.
const std::vector<SceneTable>& scene_tables();
// The comment of table `name`, "" when it has none.
std::string_view table_comment(std::string_view name);

// Every key in file order, grouped by section.
const std::vector<SceneKey>& scene_keys();

// The key of dotted name `name` ("materials.NAME.density" for every material), or null.
const SceneKey* find_scene_key(std::string_view name);

// The names directly inside table `prefix` ("" for the top level) in file order: the keys and
// tables of the next level ("contacts" -> grain_grain, grain_intruder, grain_wall).
std::vector<std::string_view> table_children(std::string_view prefix);

// polyurethane, steel and glass: the reference study's materials (docs/scene.md, section 3).
std::span<const BuiltinMaterial> builtin_materials();

// The names of the scene's materials in file order: the built-in ones first, then the
// scene's own alphabetically.
std::vector<std::string> material_names(const Scene& scene);

}  // namespace chainscope::sim
