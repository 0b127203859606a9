// One key of the scene file (sim/scene/scene_key.hpp): reading and checking its value, writing it
// back, and its columns of the docs' key table. The messages are those of docs/scene.md,
// section 1.
#include "sim/scene/scene_key.hpp"

#include <fmt/core.h>

#include <cmath>
#include <type_traits>
#include <vector>

#include "sim/scene/scene_schema.hpp"
#include "sim/scene/toml_text.hpp"

namespace chainscope::sim {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

std::string wrong_type(const toml::node& node, std::string_view expected) {
  return fmt::format("has the wrong type: expected {}, got {}", expected, type_name(node));
}

// A TOML integer or float as a double; nullopt for anything else.
std::optional<double> as_number(const toml::node& node) {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = node.as_floating_point()) return f->get();
  return std::nullopt;
}

std::string in_parentheses(std::string_view unit) { return unit.empty() ? "" : fmt::format(" ({})", unit); }

std::string integer_allowed(long long lo, long long hi) {
  return hi >= std::numeric_limits<int>::max() ? fmt::format("an integer >= {}", lo)
                                               : fmt::format("an integer in [{}, {}]", lo, hi);
}

std::string quoted_words(std::span<const std::string_view> words) {
  std::vector<std::string> quoted;
  for (const auto w : words) quoted.push_back(quote(w));
  return join(quoted);
}

std::string number_problem(const toml::node& node, Bound bound, const SceneKey& key, double& out) {
  const std::string units = in_parentheses(key.unit);
  const auto v = as_number(node);
  if (!v) return wrong_type(node, "a number" + units);
  if (!std::isfinite(*v)) return "is not allowed: expected a finite number" + units;
  if (!bound.contains(*v))
    return fmt::format("is out of range: must be {}{}{}{}", bound.text(), units, key.note.empty() ? "" : "; ", key.note);
  out = *v;
  return {};
}

std::string string_problem(const toml::node& node, std::string& out) {
  const auto* s = node.as_string();
  if (!s) return wrong_type(node, "a string (in quotes)");
  out = s->get();
  return {};
}

std::string pair_elements(std::string_view elements, std::string_view unit) {
  return unit.empty() ? std::string(elements) : fmt::format("{} in {}", elements, unit);
}

template <class T>
std::string pair_problem(const toml::node& node, const Pair<T>& k, const SceneKey& key, T& out) {
  const std::string what = pair_elements(k.elements, key.unit);
  const std::string expected = "an array of two numbers " + what;
  const auto* arr = node.as_array();
  if (!arr) return wrong_type(node, expected);
  if (arr->size() != 2)
    return fmt::format("has {} element{}: expected {}", arr->size(), arr->size() == 1 ? "" : "s", expected);
  double v[2];
  for (std::size_t i = 0; i < 2; ++i) {
    const auto n = as_number(*arr->get(i));
    if (!n) return fmt::format("has {} as element {}: expected {}", type_name(*arr->get(i)), i + 1, expected);
    if (!std::isfinite(*n)) return "is not allowed: expected finite numbers " + what;
    v[i] = *n;
  }
  if (!k.each.contains(v[0]) || !k.each.contains(v[1]))
    return fmt::format("is out of range: both must be {}{}", k.each.text(), in_parentheses(key.unit));
  if (k.rule.holds && !k.rule.holds(v[0], v[1])) return fmt::format("is not allowed: {}", k.rule.problem);
  out[0] = v[0];
  out[1] = v[1];
  return {};
}

Material& material_of(Scene& scene, std::string_view name) { return scene.materials.at(std::string(name)); }
const Material& material_of(const Scene& scene, std::string_view name) {
  return scene.materials.at(std::string(name));
}

}  // namespace

bool Bound::contains(double v) const { return (lo_closed ? v >= lo : v > lo) && (hi_closed ? v <= hi : v < hi); }

bool Bound::unbounded() const { return std::isinf(lo) && std::isinf(hi); }

std::string Bound::text() const {
  if (std::isinf(hi)) return fmt::format("{} {}", lo_closed ? ">=" : ">", lo);
  if (std::isinf(lo)) return fmt::format("{} {}", hi_closed ? "<=" : "<", hi);
  return fmt::format("in {}{}, {}{}", lo_closed ? "[" : "(", lo, hi, hi_closed ? "]" : ")");
}

std::string_view SceneKey::name() const {
  return std::visit(Overloaded{[](const MaterialNumber& k) { return k.name; },
                               [](const auto& k) { return k.field.name; }},
                    kind);
}

std::string read_key(const SceneKey& key, const toml::node& node, Scene& scene, std::string_view material) {
  return std::visit(
      Overloaded{
          [&](const Number& k) { return number_problem(node, k.bound, key, k.field.ref(scene)); },
          [&](const MaterialNumber& k) { return number_problem(node, k.bound, key, material_of(scene, material).*k.member); },
          [&](const NumberOrWord& k) -> std::string {
            const std::string allowed =
                fmt::format("a number > 0 ({}) or \"{}\" ({})", key.unit, k.word, k.word_meaning);
            if (const auto* s = node.as_string()) {
              if (s->get() != k.word) return "is not allowed: expected " + allowed;
              k.field.ref(scene) = std::nullopt;
              return {};
            }
            const auto v = as_number(node);
            if (!v) return wrong_type(node, allowed);
            if (!std::isfinite(*v) || !(*v > 0)) return "is out of range: expected " + allowed;
            k.field.ref(scene) = *v;
            return {};
          },
          [&]<class T>(const Integer<T>& k) -> std::string {
            const std::string allowed = integer_allowed(k.lo, Integer<T>::hi);
            const auto* i = node.as_integer();
            if (!i) return wrong_type(node, allowed);
            if (i->get() < k.lo || i->get() > Integer<T>::hi) return "is out of range: must be " + allowed;
            k.field.ref(scene) = static_cast<T>(i->get());
            return {};
          },
          [&](const Flag& k) -> std::string {
            const auto* b = node.as_boolean();
            if (!b) return wrong_type(node, "true or false");
            k.field.ref(scene) = b->get();
            return {};
          },
          [&](const Text& k) { return string_problem(node, k.field.ref(scene)); },
          [&](const MaterialName& k) { return string_problem(node, k.field.ref(scene)); },
          [&]<class E>(const Choice<E>& k) -> std::string {
            const std::string allowed = "one of " + quoted_words(k.words);
            const auto* s = node.as_string();
            if (!s) return wrong_type(node, allowed);
            const auto it = std::find(k.words.begin(), k.words.end(), std::string_view(s->get()));
            if (it == k.words.end()) return "is not allowed: expected " + allowed;
            k.field.ref(scene) = static_cast<E>(it - k.words.begin());
            return {};
          },
          [&]<class T>(const Pair<T>& k) { return pair_problem(node, k, key, k.field.ref(scene)); },
      },
      key.kind);
}

std::string value_text(const SceneKey& key, const Scene& scene, std::string_view material) {
  return std::visit(
      Overloaded{
          [&](const Number& k) { return format_number(k.field.get(scene)); },
          [&](const MaterialNumber& k) { return format_number(material_of(scene, material).*k.member); },
          [&](const NumberOrWord& k) {
            const auto& v = k.field.get(scene);
            return v ? format_number(*v) : quote(k.word);
          },
          [&]<class T>(const Integer<T>& k) { return fmt::format("{}", k.field.get(scene)); },
          [&](const Flag& k) { return std::string(k.field.get(scene) ? "true" : "false"); },
          [&](const Text& k) { return quote(k.field.get(scene)); },
          [&](const MaterialName& k) { return quote(k.field.get(scene)); },
          [&]<class E>(const Choice<E>& k) { return quote(k.words[static_cast<std::size_t>(k.field.get(scene))]); },
          [&]<class T>(const Pair<T>& k) {
            const auto& v = k.field.get(scene);
            return format_pair(v[0], v[1]);
          },
      },
      key.kind);
}

std::string type_text(const SceneKey& key) {
  return std::visit(Overloaded{
                        [](const Number&) { return std::string("float"); },
                        [](const MaterialNumber&) { return std::string("float"); },
                        [](const NumberOrWord& k) { return fmt::format("float or \"{}\"", k.word); },
                        [](const Flag&) { return std::string("boolean"); },
                        [](const Text&) { return std::string("string"); },
                        [](const MaterialName&) { return std::string("material"); },
                        []<class E>(const Choice<E>&) { return std::string("string"); },
                        []<class T>(const Integer<T>&) { return std::string("integer"); },
                        []<class T>(const Pair<T>&) { return std::string("pair"); },
                    },
                    key.kind);
}

std::string default_text(const SceneKey& key) {
  if (const auto* k = std::get_if<MaterialNumber>(&key.kind)) {
    std::vector<std::string> parts;
    for (const auto& m : builtin_materials()) parts.push_back(fmt::format("{} {}", m.name, format_number(m.value.*k->member)));
    return join(parts);
  }
  static const Scene defaults;
  return value_text(key, defaults);
}

std::string allowed_text(const SceneKey& key) {
  std::string own = std::visit(
      Overloaded{
          [](const Number& k) { return k.bound.unbounded() ? std::string() : k.bound.text(); },
          [](const MaterialNumber& k) { return k.bound.text(); },
          [](const NumberOrWord& k) { return fmt::format("> 0, or \"{}\"", k.word); },
          [](const Flag&) { return std::string(); },
          [](const Text&) { return std::string(); },
          [](const MaterialName&) { return std::string("a defined material"); },
          []<class E>(const Choice<E>& k) { return quoted_words(k.words); },
          []<class T>(const Integer<T>& k) { return fmt::format(">= {}", k.lo); },
          []<class T>(const Pair<T>& k) {
            std::vector<std::string> parts;
            if (!k.each.unbounded()) parts.push_back("both " + k.each.text());
            if (k.rule.holds) parts.emplace_back(k.rule.allowed);
            return join(parts);
          },
      },
      key.kind);
  if (key.check.allowed.empty()) return own;
  return own.empty() ? std::string(key.check.allowed) : fmt::format("{}; {}", own, key.check.allowed);
}

}  // namespace chainscope::sim
