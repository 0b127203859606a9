// Scene file loading (docs/scene.md). The TOML text is parsed with toml++, `--set`
// overrides are written into the parsed table, and only then is every key read and
// checked, so a value from the command line meets exactly the same checks and messages as
// one from the file. Messages say where the value came from: "file:line:column" or
// "--set KEY=VALUE". What each key is, and how its value is read and checked, is its row
// of the schema (sim/scene/scene_schema.cpp); this file walks the tables and reports.
#include "sim/scene/scene_loader.hpp"

#include <fmt/core.h>

#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <span>
#include <sstream>
#include <utility>

#include "sim/scene/closest_key.hpp"
#include "sim/model/errors.hpp"
#include "sim/scene/scene_checks.hpp"
#include "sim/scene/scene_schema.hpp"
#include "sim/scene/toml_text.hpp"

namespace chainscope::sim {
namespace {

// Every full dotted leaf key, the built-in materials' for materials.NAME, for suggesting a
// key that sits in another table.
std::vector<std::string> all_leaf_keys() {
  std::vector<std::string> out;
  for (const auto& key : scene_keys()) {
    const std::string_view name = key.name();
    const auto at = name.find(".NAME.");
    if (at == std::string_view::npos) {
      out.emplace_back(name);
      continue;
    }
    for (const auto& m : builtin_materials())
      out.push_back(fmt::format("{}.{}{}", name.substr(0, at), m.name, name.substr(at + 5)));
  }
  return out;
}

class Loader {
 public:
  Loader(std::string origin) : origin_(std::move(origin)) {}

  void apply_override(toml::table& root, const std::string& text);
  Scene read(const toml::table& root, std::filesystem::path base_dir) const;

 private:
  // Where a value came from: "file:line:col", "--set KEY=VALUE", or the file alone.
  std::string where(std::string_view key, const toml::node* node) const {
    if (node && node->source().path) {
      const auto& path = *node->source().path;
      if (path != origin_) return path;  // parsed from an override, whose label is its "path"
      if (node->source().begin.line > 0)
        return fmt::format("{}:{}:{}", origin_, node->source().begin.line, node->source().begin.column);
    }
    // Bare-word overrides and tables created by an override carry no source: match the key.
    for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
      const auto& k = it->first;
      if (k == key || (key.starts_with(k) && key[k.size()] == '.') ||
          (k.starts_with(key) && k.size() > key.size() && k[key.size()] == '.'))
        return it->second;
    }
    return origin_;
  }

  // "<where>: `key` = value <problem>". A null node means the key was not given (default).
  [[noreturn]] void fail(std::string_view key, const toml::node* node, std::string_view problem,
                         std::string_view default_value = {}) const {
    const std::string value = node ? render(*node) : fmt::format("{} (default)", default_value);
    throw InputError(fmt::format("{}: `{}` = {} {}", where(key, node), key, value, problem));
  }
  [[noreturn]] void fail_type(std::string_view key, const toml::node& node, std::string_view expected) const {
    fail(key, &node, fmt::format("has the wrong type: expected {}, got {}", expected, type_name(node)));
  }

  // The table at `node` named `prefix` ("" for the top level; "materials.steel"), whose
  // keys are those of schema table `pattern` ("materials.NAME"): each key read into `scene`.
  void read_table(const toml::node& node, const std::string& prefix, const std::string& pattern, Scene& scene,
                  std::string_view material = {}) const;
  // [materials]: tables of free names, each either a built-in material changed field by field
  // or a new one with every field.
  void read_materials(const toml::node& node, Scene& scene) const;
  // A table's keys are all known, or the first unknown one fails with a suggestion.
  void check_known(const toml::table& table, const std::string& prefix,
                   const std::vector<std::string_view>& known) const;

  std::string origin_;
  std::vector<std::pair<std::string, std::string>> overrides_;  // dotted key, "--set ..." label
};

void Loader::check_known(const toml::table& table, const std::string& prefix,
                         const std::vector<std::string_view>& known) const {
  for (const auto& [k, v] : table) {
    const auto name = k.str();
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    const std::string key = prefix.empty() ? std::string(name) : fmt::format("{}.{}", prefix, name);
    const std::string hint = closest_key(prefix, name, known, all_leaf_keys());
    throw InputError(fmt::format("{}: unknown key `{}` (= {}){} The {} are: {}", where(key, &v), key, render(v),
                                 hint.empty() ? "." : fmt::format("; did you mean `{}`?", hint),
                                 prefix.empty() ? "sections" : fmt::format("keys of [{}]", prefix), join(known)));
  }
}

void Loader::read_table(const toml::node& node, const std::string& prefix, const std::string& pattern, Scene& scene,
                        std::string_view material) const {
  const auto children = table_children(pattern);
  const auto* table = node.as_table();
  if (!table) {
    std::vector<std::string> inline_keys;
    for (const auto c : children) inline_keys.push_back(fmt::format("{} = ...", c));
    fail_type(prefix, node,
              pattern.find('.') == std::string::npos ? fmt::format("a table [{}]", prefix)
              : material.empty()                     ? fmt::format("a table {{ {} }}", join(inline_keys))
                                                     : fmt::format("a table with {}", join(children)));
  }
  check_known(*table, prefix, children);
  for (const auto child : children) {
    const auto* value = table->get(child);
    const auto join_key = [&](std::string_view p) { return p.empty() ? std::string(child) : fmt::format("{}.{}", p, child); };
    const std::string key = join_key(prefix), key_pattern = join_key(pattern);
    if (const auto* row = find_scene_key(key_pattern)) {
      if (!value) continue;
      const std::string problem = read_key(*row, *value, scene, material);
      if (!problem.empty()) fail(key, value, problem);
    } else if (key_pattern == "materials") {
      if (value) read_materials(*value, scene);
    } else if (value) {
      read_table(*value, key, key_pattern, scene, material);
    }
  }
}

void Loader::read_materials(const toml::node& node, Scene& scene) const {
  if (!node.is_table()) fail_type("materials", node, "a table of named materials [materials.NAME]");
  const auto fields = table_children("materials.NAME");
  std::vector<std::string> builtin_names;
  for (const auto& b : builtin_materials()) builtin_names.emplace_back(b.name);
  for (const auto& [k, v] : *node.as_table()) {
    const std::string name(k.str());
    const std::string prefix = "materials." + toml_key(name);
    const bool builtin = std::find(builtin_names.begin(), builtin_names.end(), name) != builtin_names.end();
    if (const auto* table = v.as_table(); table && !builtin) {
      check_known(*table, prefix, fields);
      std::vector<std::string> missing;
      for (const auto f : fields)
        if (!table->contains(f)) missing.emplace_back(f);
      if (!missing.empty())
        throw InputError(fmt::format(
            "{}: `{}` = {} is a new material, so it needs all of {}; missing: {} (only the built-in {} and {} have "
            "defaults)",
            where(prefix, &v), prefix, render(v), join(fields), join(missing),
            join(std::span(builtin_names).first(builtin_names.size() - 1)), builtin_names.back()));
    }
    scene.materials.try_emplace(name);
    read_table(v, prefix, "materials.NAME", scene, name);
  }
}

void Loader::apply_override(toml::table& root, const std::string& text) {
  const std::string label = "--set " + text;
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError(fmt::format("{}: expected KEY=VALUE, e.g. --set basal.scale=0.1", label));
  const auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  const std::string key = trim(text.substr(0, eq));
  const std::string value = trim(text.substr(eq + 1));
  if (key.empty()) throw InputError(fmt::format("{}: the key before '=' is empty (expected e.g. basal.scale=0.1)", label));
  std::vector<std::string> parts;
  for (std::size_t b = 0;;) {
    const auto dot = key.find('.', b);
    parts.push_back(key.substr(b, dot == std::string::npos ? std::string::npos : dot - b));
    if (parts.back().empty())
      throw InputError(fmt::format("{}: key `{}` has an empty part (expected e.g. basal.scale=0.1)", label, key));
    if (dot == std::string::npos) break;
    b = dot + 1;
  }

  // VALUE is TOML (0.1, [-0.1, 0], true, "x"); a bare word that is not TOML (auto,
  // travel, steel, a file name) is taken as a string.
  toml::table parsed;
  bool is_toml = false;
  try {
    parsed = toml::parse("v = " + value, std::string_view(label));
    is_toml = parsed.size() == 1 && parsed.contains("v");
  } catch (const toml::parse_error&) {
    // Digits that TOML refuses are a number too large for an integer, not a word.
    const bool digits = !value.empty() && value.find_first_not_of("+-0123456789_") == std::string::npos &&
                        value.find_first_of("0123456789") != std::string::npos;
    if (digits)
      throw InputError(fmt::format("{}: `{}` = {} is out of range: an integer lies in -9223372036854775808 .. "
                                   "9223372036854775807",
                                   label, key, value));
  }

  toml::table* table = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* next = table->get(parts[i]);
    if (!next) next = table->insert(parts[i], toml::table{}).first->second.as_table();
    if (!next->is_table()) {
      std::string prefix;
      for (std::size_t j = 0; j <= i; ++j) prefix += (j ? "." : "") + parts[j];
      throw InputError(fmt::format("{}: `{}` is {} ({}), not a table, so `{}` cannot be set", label, prefix,
                                   type_name(*next), render(*next), key));
    }
    table = next->as_table();
  }
  if (is_toml)
    parsed.get("v")->visit([&](auto& n) { table->insert_or_assign(parts.back(), std::move(n)); });
  else
    table->insert_or_assign(parts.back(), value);
  overrides_.emplace_back(key, label);
}


Scene Loader::read(const toml::table& root, std::filesystem::path base_dir) const {
  Scene scene;
  scene.base_dir = std::move(base_dir);
  read_table(root, "", "", scene);

  // Checks across keys. A key that was not given is reported with its default value.
  const auto fail_at = [&](const SceneKey& key, std::string_view problem) {
    const std::string name(key.name());
    fail(name, root.at_path(name).node(), problem, value_text(key, scene));
  };
  for (const auto& key : scene_keys())
    if (const auto* k = std::get_if<MaterialName>(&key.kind))
      if (const std::string problem = material_problem(scene, k->field.get(scene)); !problem.empty())
        fail_at(key, problem);
  for (const auto& key : scene_keys())
    if (key.check.problem)
      if (const std::string problem = key.check.problem(scene); !problem.empty()) fail_at(key, problem);
  return scene;
}

}  // namespace

std::filesystem::path resolve_grain_file(const Scene& scene) {
  if (scene.grains.file.empty()) return {};
  const std::filesystem::path file(scene.grains.file);
  return file.is_absolute() ? file : scene.base_dir / file;
}

Scene load_scene_string(std::string_view toml_text, std::string_view origin, const std::filesystem::path& base_dir,
                        const std::vector<std::string>& overrides) {
  Loader loader{std::string(origin)};
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view(origin));
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", origin, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  for (const auto& o : overrides) loader.apply_override(root, o);
  return loader.read(root, base_dir);
}

Scene load_scene_file(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(fmt::format("scene file `{}` does not exist", path.string()));
  if (std::filesystem::is_directory(path, ec))
    throw InputError(fmt::format("scene file `{}` is a directory, expected a .toml file", path.string()));
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in)
    throw InputError(fmt::format("scene file `{}` cannot be read", path.string()));
  const auto base_dir = std::filesystem::absolute(path, ec).parent_path().lexically_normal();
  return load_scene_string(text.str(), path.string(), base_dir, overrides);
}

}  // namespace chainscope::sim
