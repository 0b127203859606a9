// Scene file (TOML, docs/scene.md): parsing and validation; the inverse (resolved scene to
// TOML) is scene_to_toml.hpp. Every key has its reference default; unknown keys, wrong types
// and out-of-range values throw InputError naming the key, the value and what is allowed.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/scene/scene.hpp"
#include "sim/scene/scene_to_toml.hpp"  // the inverse

namespace chainscope::sim {

// Loads a scene file. `overrides` are "KEY=VALUE" strings (from --set), applied on top of
// the file with the same checks. Relative grains.file is resolved against the file's folder.
Scene load_scene_file(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});

// Same from TOML text; `origin` names the source in messages, `base_dir` resolves grains.file.
Scene load_scene_string(std::string_view toml_text, std::string_view origin,
                        const std::filesystem::path& base_dir = {},
                        const std::vector<std::string>& overrides = {});

// grains.file as a path to open: relative names are taken from scene.base_dir (the scene
// file's folder). Empty when the scene has no grain file.
std::filesystem::path resolve_grain_file(const Scene& scene);

}  // namespace chainscope::sim
