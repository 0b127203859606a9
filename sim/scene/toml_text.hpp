// TOML text of values, as the scene printer writes them and error messages show them
// (docs/scene.md, section 1): numbers in the shortest form that reads back to the same
// double, strings quoted and escaped, keys bare when TOML allows.
#pragma once
#include <toml++/toml.h>

#include <string>
#include <string_view>

namespace chainscope::sim {

// Shortest text that reads back to `v`, always a TOML float: 0.4, 1.0, 4.14e6, 3.2e-6.
std::string format_number(double v);

// `[a, b]` with both numbers as format_number writes them.
std::string format_pair(double a, double b);

// A TOML basic string: "text" with quotes, backslashes and control characters escaped.
std::string quote(std::string_view text);

// A table key as TOML writes it: bare (steel) when it may be, quoted ("brass alloy") if not.
std::string toml_key(std::string_view key);

// A parsed value as TOML text, inline tables included: 0.1, [1, "x"], { density = 3 }.
std::string render(const toml::node& node);

// What a value is, for "expected X, got Y": "a string", "an integer", "a table", ...
std::string type_name(const toml::node& node);

// `items` (strings or string_views) separated by `sep`.
template <class Strings>
std::string join(const Strings& items, std::string_view sep = ", ") {
  std::string out;
  bool first = true;
  for (const auto& item : items) {
    if (!first) out += sep;
    out += item;
    first = false;
  }
  return out;
}

}  // namespace chainscope::sim
