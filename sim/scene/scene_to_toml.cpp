// The resolved scene as TOML text (sim/scene/scene_to_toml.hpp): the tables of the schema in file
// order, one "key = value   # comment" line per key, the comments aligned in one column;
// tables inside a section are written inline, [materials.NAME] once per material.
#include "sim/scene/scene_to_toml.hpp"

#include <fmt/core.h>

#include "sim/scene/scene_schema.hpp"
#include "sim/scene/toml_text.hpp"

namespace chainscope::sim {
namespace {

void line(std::string& out, const std::string& text, std::string_view comment = {}) {
  out += text;
  if (!comment.empty()) {
    constexpr std::size_t kColumn = 31;
    out += std::string(text.size() + 1 < kColumn ? kColumn - text.size() - 1 : 1, ' ');
    out += "# ";
    out += comment;
  }
  out += '\n';
}

std::string dotted(std::string_view prefix, std::string_view name) { return fmt::format("{}.{}", prefix, name); }

// The keys of table `pattern` ("basal", "materials.NAME"), tables inside it inline.
void table_lines(std::string& out, const Scene& scene, std::string_view pattern, std::string_view material = {}) {
  for (const auto child : table_children(pattern)) {
    const std::string name = dotted(pattern, child);
    if (const auto* key = find_scene_key(name)) {
      line(out, fmt::format("{} = {}", child, value_text(*key, scene, material)), key->comment);
      continue;
    }
    std::vector<std::string> fields;
    for (const auto field : table_children(name))
      fields.push_back(fmt::format("{} = {}", field, value_text(*find_scene_key(dotted(name, field)), scene, material)));
    line(out, fmt::format("{} = {{ {} }}", child, join(fields)), table_comment(name));
  }
}

}  // namespace

std::string scene_to_toml(const Scene& scene) {
  std::string out;
  out += "# chainscope scene, resolved: every key with the value in force (defaults filled in).\n";
  out += "# Units are SI (m, kg, s, Pa).\n";
  for (const auto section : table_children("")) {
    out += '\n';
    if (section == "materials") {
      for (const auto& name : material_names(scene)) {
        out += fmt::format("[materials.{}]\n", toml_key(name));
        table_lines(out, scene, "materials.NAME", name);
      }
      continue;
    }
    line(out, fmt::format("[{}]", section), table_comment(section));
    table_lines(out, scene, section);
  }
  return out;
}

}  // namespace chainscope::sim
