// The key table of docs/scene.md, section 2, made from the schema (sim/scene/scene_schema.hpp):
// `chainscope scene --keys-markdown` prints it, and a test checks that the docs hold it.
#pragma once
#include <string>

namespace chainscope::sim {

// A Markdown table, one row per key: name, type, default, allowed, unit, meaning.
std::string scene_key_table_markdown();

}  // namespace chainscope::sim
