// The key table of docs/scene.md, section 2 (sim/scene/scene_key_table.hpp).
#include "sim/scene/scene_key_table.hpp"

#include <fmt/core.h>

#include <vector>

#include "sim/scene/scene_schema.hpp"
#include "sim/scene/toml_text.hpp"

namespace chainscope::sim {
namespace {

// Text in a cell of a Markdown table: '|' escaped.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string scene_key_table_markdown() {
  std::string out = "| name | type | default | allowed | unit | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& key : scene_keys()) {
    std::vector<std::string_view> meaning{key.help};
    for (const auto part : {key.note, key.more})
      if (!part.empty()) meaning.push_back(part);
    const std::string cells[] = {fmt::format("`{}`", key.name()), cell(type_text(key)), cell(default_text(key)),
                                 cell(allowed_text(key)), key.unit.empty() ? "-" : cell(key.unit),
                                 cell(join(meaning, "; "))};
    out += '|';
    for (const auto& c : cells) out += c.empty() ? " |" : fmt::format(" {} |", c);
    out += '\n';
  }
  return out;
}

}  // namespace chainscope::sim
