// Dotted names of the scene file ("contacts.grain_grain.restitution"): the table and the
// section a name is in, and its last part.
#pragma once
#include <string_view>

namespace chainscope::sim {

// "contacts.grain_grain" for "contacts.grain_grain.restitution"; "" for a top-level name.
inline std::string_view parent_of(std::string_view dotted) {
  const auto dot = dotted.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : dotted.substr(0, dot);
}

// "contacts" for "contacts.grain_grain.restitution": the section a name is in.
inline std::string_view section_of(std::string_view dotted) { return dotted.substr(0, dotted.find('.')); }

// A top-level name: "contacts", not "contacts.grain_grain".
inline bool is_section(std::string_view dotted) { return dotted.find('.') == std::string_view::npos; }

// "restitution" for "contacts.grain_grain.restitution".
inline std::string_view last_part(std::string_view dotted) {
  const auto dot = dotted.rfind('.');
  return dot == std::string_view::npos ? dotted : dotted.substr(dot + 1);
}

}  // namespace chainscope::sim
