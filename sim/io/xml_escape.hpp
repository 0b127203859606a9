// Text for an XML or HTML document: &, <, > and " written as entities, so that any text
// (a file name, a scene's material name) can stand in an element or an attribute value.
#pragma once
#include <string>
#include <string_view>

namespace chainscope::sim {

inline std::string xml_escaped(std::string_view text) {
  std::string s;
  s.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': s += "&amp;"; break;
      case '<': s += "&lt;"; break;
      case '>': s += "&gt;"; break;
      case '"': s += "&quot;"; break;
      default: s.push_back(c);
    }
  }
  return s;
}

}  // namespace chainscope::sim
