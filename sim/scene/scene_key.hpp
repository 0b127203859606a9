// One key of the scene file as the schema describes it (sim/scene/scene_schema.cpp): its kind,
// which carries the Scene member it binds to, its default and the values it allows; its
// unit and its help. The loader, `chainscope scene` and the key table of docs/scene.md,
// section 2, are all made from these descriptions.
#pragma once
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include <toml++/toml.h>

#include "sim/scene/scene.hpp"

namespace chainscope::sim {

// Allowed range of a number, written "> 0", ">= 0" or "in (0, 1]".
struct Bound {
  double lo = -std::numeric_limits<double>::infinity();
  bool lo_closed = false;
  double hi = std::numeric_limits<double>::infinity();
  bool hi_closed = false;

  bool contains(double v) const;
  bool unbounded() const;
  std::string text() const;  // plain numbers ("0", not TOML's "0.0")
};
inline constexpr Bound kAnyNumber{};
inline constexpr Bound kPositive{0, false};
inline constexpr Bound kNonNegative{0, true};

// The member of Scene a key is stored in; the key's dotted name is the member's path.
template <class T>
struct Field {
  std::string_view name;
  T& (*ref)(Scene&);
  const T& (*get)(const Scene&);
};

template <class T>
Field<T> make_field(std::string_view name, T& (*ref)(Scene&), const T& (*get)(const Scene&)) {
  return {name, ref, get};
}

// CHAINSCOPE_SCENE_FIELD(cell.width): the key "cell.width", stored in Scene::cell.width.
#define CHAINSCOPE_SCENE_FIELD(path)                                                   \
  ::chainscope::sim::make_field(                                                       \
      #path, +[](::chainscope::sim::Scene& s) -> auto& { return s.path; },            \
      +[](const ::chainscope::sim::Scene& s) -> auto& { return s.path; })

// The kinds of key. Each holds its field, its default (`fallback`) and what it allows.

// A finite float (a TOML integer is taken as one) within `bound`.
struct Number {
  Field<double> field;
  double fallback;
  Bound bound = kAnyNumber;
};

// A float > 0, or `word` for the case without a number (run.dt = "auto": computed;
// run.duration = "travel": until the intruder arrives). The Scene holds nullopt for the word.
struct NumberOrWord {
  Field<std::optional<double>> field;
  std::optional<double> fallback;
  std::string_view word;
  std::string_view word_meaning;
};

// An integer >= lo (and <= hi, what both T and a TOML integer hold).
template <class T>
struct Integer {
  static constexpr long long hi =
      static_cast<long long>(std::min<unsigned long long>(std::numeric_limits<long long>::max(), std::numeric_limits<T>::max()));
  Field<T> field;
  T fallback;
  long long lo = 0;
};

struct Flag {
  Field<bool> field;
  bool fallback;
};

// Any string.
struct Text {
  Field<std::string> field;
  std::string_view fallback;
};

// The name of a built-in material or of a [materials.NAME] table of the scene.
struct MaterialName {
  Field<std::string> field;
  std::string_view fallback;
};

// One of `words` (a string), stored as the enum value of the same index.
template <class E>
struct Choice {
  Field<E> field;
  E fallback;
  std::span<const std::string_view> words;
};

// A rule between the two numbers of a pair, beyond each one's bound: `holds` tells whether
// it is kept, `allowed` says it in short ("small <= large"), `problem` when it is broken.
struct PairRule {
  std::string_view allowed;
  bool (*holds)(double first, double second) = nullptr;
  std::string_view problem;
};

// An array of two finite numbers, named by `elements` ("[x, y]"), each within `each`.
template <class T>
struct Pair {
  Field<T> field;
  std::array<double, 2> fallback;
  std::string_view elements;
  Bound each = kAnyNumber;
  PairRule rule = {};
};

// A number of every [materials.NAME] table; `name` is "materials.NAME.<field>". The
// defaults are those of the built-in materials (scene_schema.hpp).
struct MaterialNumber {
  std::string_view name;
  double Material::*member;
  Bound bound;
};

// A new enum or member type of a key is a new alternative here.
using KeyKind = std::variant<Number, NumberOrWord, Integer<int>, Integer<std::uint64_t>, Flag, Text, MaterialName,
                             Choice<BasalRule>, Choice<IntruderDrive>, Choice<CreepCrossing>, Pair<std::array<double, 2>>,
                             Pair<Eigen::Vector2d>, MaterialNumber>;

// A check against other keys, made once every key is read: what it allows in words, and the
// problem with the scene's value ("" when there is none).
struct CrossCheck {
  std::string_view allowed;
  std::string (*problem)(const Scene&) = nullptr;
};

struct SceneKey {
  KeyKind kind;
  std::string_view unit = {};     // SI; empty when dimensionless
  std::string_view help;          // the meaning, one line: the start of the docs' meaning
  std::string_view note = {};     // what the allowed range means: in the docs and the out-of-range message
  std::string_view more = {};     // the docs only: the rest of the meaning
  std::string_view comment = {};  // the TOML comment `chainscope scene` prints after the value
  CrossCheck check = {};

  // The dotted name: "cell.width", "materials.NAME.density".
  std::string_view name() const;
};

// Reading a key's value from TOML into `scene` (for materials.NAME keys, into the material
// `material`, which must exist). Returns "" or the problem with the value, worded to follow
// "`key` = value": "has the wrong type: expected a number (m), got a string", "is out of
// range: must be > 0 (m)".
std::string read_key(const SceneKey& key, const toml::node& node, Scene& scene, std::string_view material = {});

// The key's value in `scene` as TOML text (format_number, quote): 0.4, "steel", [0.004, 0.005].
std::string value_text(const SceneKey& key, const Scene& scene, std::string_view material = {});

// For the key table of docs/scene.md, section 2: the key's type ("float", "pair"), default
// as TOML text, and allowed values in words ("> 0", "a defined material").
std::string type_text(const SceneKey& key);
std::string default_text(const SceneKey& key);
std::string allowed_text(const SceneKey& key);

}  // namespace chainscope::sim
