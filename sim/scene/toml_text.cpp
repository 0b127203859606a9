// TOML text of values (sim/scene/toml_text.hpp).
#include "sim/scene/toml_text.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace chainscope::sim {

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  const double a = std::fabs(v);
  std::string s;
  if (a != 0 && (a >= 1e6 || a < 1e-3)) {
    // Scientific with the fewest digits that round-trip, exponent without '+' or leading
    // zeros: 4.14e6, 3.2e-6 (as people write them).
    for (int digits = 0; digits <= 17; ++digits) {
      s = fmt::format("{:.{}e}", v, digits);
      if (std::strtod(s.c_str(), nullptr) == v) break;
    }
    const auto e = s.find('e');
    return fmt::format("{}e{}", s.substr(0, e), std::atoi(s.c_str() + e + 1));
  }
  s = fmt::format("{}", v);  // shortest round-trip, fixed notation in this range
  if (s.find_first_of(".e") == std::string::npos) s += ".0";  // keep it a TOML float
  return s;
}

std::string format_pair(double a, double b) { return fmt::format("[{}, {}]", format_number(a), format_number(b)); }

std::string quote(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(static_cast<unsigned char>(c)));
        else
          out += c;
    }
  }
  return out + "\"";
}

namespace {
bool is_bare_key(std::string_view key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}
}  // namespace

std::string toml_key(std::string_view key) { return is_bare_key(key) ? std::string(key) : quote(key); }

std::string render(const toml::node& node) {
  if (const auto* v = node.as_integer()) return fmt::format("{}", v->get());
  if (const auto* v = node.as_floating_point()) return format_number(v->get());
  if (const auto* v = node.as_string()) return quote(v->get());
  if (const auto* v = node.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* arr = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < arr->size(); ++i) out += (i ? ", " : "") + render(*arr->get(i));
    return out + "]";
  }
  if (const auto* tbl = node.as_table()) {
    std::string out = "{";
    bool first = true;
    for (const auto& [k, v] : *tbl) {
      out += fmt::format("{} {} = {}", first ? "" : ",", toml_key(k.str()), render(v));
      first = false;
    }
    return out + (first ? "}" : " }");
  }
  std::ostringstream os;  // dates and times
  node.visit([&](const auto& n) {
    if constexpr (toml::is_date<decltype(n)> || toml::is_time<decltype(n)> || toml::is_date_time<decltype(n)>)
      os << n;
  });
  return os.str();
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date/time";
  }
}

}  // namespace chainscope::sim
