// Scene file loading (docs/scene.md). The TOML text is parsed with toml++, `--set`
// overrides are written into the parsed table, and only then is every key read and
// checked, so a value from the command line meets exactly the same checks and messages as
// one from the file. Messages say where the value came from: "file:line:column" or
// "--set KEY=VALUE".
#include "sim/scene_loader.hpp"

#include <fmt/core.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include "sim/closest_key.hpp"
#include "sim/errors.hpp"
#include "sim/toml_text.hpp"

namespace chainscope::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Random close packing of the bidisperse mixture (docs/scene.md, section 5): above it no
// packing exists.
constexpr double kMaxPackingFraction = 0.84;
// Material names the Scene defines by default; a [materials.X] table for them may give
// any subset of the fields, a new name must give all three.
constexpr std::string_view kBuiltinMaterials[] = {"polyurethane", "steel", "glass"};
constexpr std::string_view kMaterialKeys[] = {"youngs_modulus", "poisson_ratio", "density"};

// Every section and its keys, in the order of docs/scene.md, section 2. Used for unknown-key
// checks and suggestions.
struct SectionKeys {
  std::string_view name;
  std::vector<std::string_view> keys;
};
const std::vector<SectionKeys>& schema() {
  static const std::vector<SectionKeys> s{
      {"cell", {"width", "height"}},
      {"grains", {"packing_fraction", "diameters", "number_ratio", "thickness", "material", "seed", "file"}},
      {"intruder", {"enabled", "diameter", "thickness", "material", "start", "end", "speed"}},
      {"walls", {"material"}},
      {"materials", {}},  // names are free; each holds kMaterialKeys
      {"contacts", {"grain_grain", "grain_intruder", "grain_wall"}},
      {"basal",
       {"grain_dynamic", "grain_static", "intruder_dynamic", "threshold_speed", "gravity", "scale", "rule",
        "creep_time"}},
      {"run",
       {"dt", "dt_safety", "duration", "relax_time", "threads", "frame_interval", "drag_interval", "skin",
        "max_overlap"}},
      {"speed",
       {"sleep", "sleep_speed", "sleep_delay", "sleep_creep_speed", "skin_rebuild", "frictionless_skip", "basal_skip",
        "frame_skip"}},
      {"output", {"frames", "contacts", "events"}},
  };
  return s;
}

// Every full dotted leaf key, for suggesting a key that sits in another section.
std::vector<std::string> all_leaf_keys() {
  std::vector<std::string> out;
  for (const auto& sec : schema()) {
    if (sec.name == "contacts") {
      for (const auto k : sec.keys)
        for (const auto f : {"restitution", "friction"}) out.push_back(fmt::format("contacts.{}.{}", k, f));
    } else if (sec.name == "materials") {
      for (const auto m : kBuiltinMaterials)
        for (const auto f : kMaterialKeys) out.push_back(fmt::format("materials.{}.{}", m, f));
    } else {
      for (const auto k : sec.keys) out.push_back(fmt::format("{}.{}", sec.name, k));
    }
  }
  return out;
}

// The closest known key to `key` (the unknown key's last part) in table `prefix`, or "".
std::string suggest(std::string_view prefix, std::string_view key, const std::vector<std::string_view>& known) {
  return closest_key(prefix, key, known, all_leaf_keys());
}

// ---------------------------------------------------------------------------------------
// Allowed ranges of numbers, printed as "> 0", ">= 0" or "in (0, 1]".

struct Bound {
  double lo = -kInf;
  bool lo_closed = false;
  double hi = kInf;
  bool hi_closed = false;

  bool contains(double v) const {
    return (lo_closed ? v >= lo : v > lo) && (hi_closed ? v <= hi : v < hi);
  }
  std::string text() const {  // plain numbers ("0", not TOML's "0.0")
    if (std::isinf(hi)) return fmt::format("{} {}", lo_closed ? ">=" : ">", lo);
    if (std::isinf(lo)) return fmt::format("{} {}", hi_closed ? "<=" : "<", hi);
    return fmt::format("in {}{}, {}{}", lo_closed ? "[" : "(", lo, hi, hi_closed ? "]" : ")");
  }
};
constexpr Bound kPositive{0, false};
constexpr Bound kNonNegative{0, true};

// ---------------------------------------------------------------------------------------

class Loader;

// One table of the scene (e.g. [basal]): rejects unknown keys on construction, then reads
// and checks its keys one by one.
class Section {
 public:
  Section(const Loader& loader, std::string prefix, const toml::node* node, std::vector<std::string_view> keys,
          std::string_view table_hint = {});

  const toml::table* table() const { return table_; }
  const toml::node* get(std::string_view k) const { return table_ ? table_->get(k) : nullptr; }
  std::string key(std::string_view k) const { return fmt::format("{}.{}", prefix_, k); }

  void number(std::string_view k, double& out, Bound bound, std::string_view unit = {}, std::string_view hint = {}) const;
  void number_or_word(std::string_view k, std::optional<double>& out, std::string_view word, std::string_view unit,
                      std::string_view meaning) const;
  void integer(std::string_view k, long long& out, long long lo, long long hi) const;
  void boolean(std::string_view k, bool& out) const;
  void string(std::string_view k, std::string& out) const;
  // One of `words` (a string); returns its index in `words`, or -1 when the key is absent.
  int choice(std::string_view k, const std::vector<std::string_view>& words) const;
  // An array of two finite numbers; returns false when the key is absent.
  bool pair(std::string_view k, double& a, double& b, std::string_view what) const;

 private:
  const Loader& loader_;
  std::string prefix_;
  const toml::table* table_ = nullptr;
};

class Loader {
 public:
  Loader(std::string origin) : origin_(std::move(origin)) {}

  void apply_override(toml::table& root, const std::string& text);
  Scene read(const toml::table& root, std::filesystem::path base_dir) const;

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

 private:
  std::string origin_;
  std::vector<std::pair<std::string, std::string>> overrides_;  // dotted key, "--set ..." label
};

Section::Section(const Loader& loader, std::string prefix, const toml::node* node, std::vector<std::string_view> keys,
                 std::string_view table_hint)
    : loader_(loader), prefix_(std::move(prefix)) {
  if (!node) return;
  table_ = node->as_table();
  if (!table_)
    loader_.fail_type(prefix_, *node,
                      table_hint.empty() ? fmt::format("a table [{}]", prefix_) : std::string(table_hint));
  for (const auto& [k, v] : *table_) {
    const auto name = k.str();
    if (std::find(keys.begin(), keys.end(), name) != keys.end()) continue;
    std::vector<std::string> known(keys.begin(), keys.end());
    const std::string hint = suggest(prefix_, name, keys);
    throw InputError(fmt::format("{}: unknown key `{}` (= {}){} The keys of [{}] are: {}", loader_.where(key(name), &v),
                                 key(name), render(v), hint.empty() ? "." : fmt::format("; did you mean `{}`?", hint),
                                 prefix_, join(known)));
  }
}

void Section::number(std::string_view k, double& out, Bound bound, std::string_view unit, std::string_view hint) const {
  const auto* node = get(k);
  if (!node) return;
  const std::string units = unit.empty() ? "" : fmt::format(" ({})", unit);
  double v = 0;
  if (const auto* i = node->as_integer())
    v = static_cast<double>(i->get());
  else if (const auto* f = node->as_floating_point())
    v = f->get();
  else
    loader_.fail_type(key(k), *node, "a number" + units);
  if (!std::isfinite(v)) loader_.fail(key(k), node, "is not allowed: expected a finite number" + units);
  if (!bound.contains(v))
    loader_.fail(key(k), node,
                 fmt::format("is out of range: must be {}{}{}", bound.text(), units, hint.empty() ? "" : "; ") + std::string(hint));
  out = v;
}

void Section::number_or_word(std::string_view k, std::optional<double>& out, std::string_view word,
                             std::string_view unit, std::string_view meaning) const {
  const auto* node = get(k);
  if (!node) return;
  const std::string allowed = fmt::format("a number > 0 ({}) or \"{}\" ({})", unit, word, meaning);
  if (const auto* s = node->as_string()) {
    if (s->get() != word) loader_.fail(key(k), node, "is not allowed: expected " + allowed);
    out = std::nullopt;
    return;
  }
  double v = 0;
  if (const auto* i = node->as_integer())
    v = static_cast<double>(i->get());
  else if (const auto* f = node->as_floating_point())
    v = f->get();
  else
    loader_.fail_type(key(k), *node, allowed);
  if (!std::isfinite(v) || !(v > 0)) loader_.fail(key(k), node, "is out of range: expected " + allowed);
  out = v;
}

void Section::integer(std::string_view k, long long& out, long long lo, long long hi) const {
  const auto* node = get(k);
  if (!node) return;
  const std::string allowed = hi >= std::numeric_limits<int>::max()
                                  ? fmt::format("an integer >= {}", lo)
                                  : fmt::format("an integer in [{}, {}]", lo, hi);
  const auto* i = node->as_integer();
  if (!i) loader_.fail_type(key(k), *node, allowed);
  if (i->get() < lo || i->get() > hi) loader_.fail(key(k), node, "is out of range: must be " + allowed);
  out = i->get();
}

void Section::boolean(std::string_view k, bool& out) const {
  const auto* node = get(k);
  if (!node) return;
  const auto* b = node->as_boolean();
  if (!b) loader_.fail_type(key(k), *node, "true or false");
  out = b->get();
}

void Section::string(std::string_view k, std::string& out) const {
  const auto* node = get(k);
  if (!node) return;
  const auto* s = node->as_string();
  if (!s) loader_.fail_type(key(k), *node, "a string (in quotes)");
  out = s->get();
}

int Section::choice(std::string_view k, const std::vector<std::string_view>& words) const {
  const auto* node = get(k);
  if (!node) return -1;
  std::vector<std::string> quoted;
  for (const auto w : words) quoted.push_back(fmt::format("\"{}\"", w));
  const std::string allowed = "one of " + join(quoted);
  const auto* s = node->as_string();
  if (!s) loader_.fail_type(key(k), *node, allowed);
  const auto it = std::find(words.begin(), words.end(), std::string_view(s->get()));
  if (it == words.end()) loader_.fail(key(k), node, "is not allowed: expected " + allowed);
  return static_cast<int>(it - words.begin());
}

bool Section::pair(std::string_view k, double& a, double& b, std::string_view what) const {
  const auto* node = get(k);
  if (!node) return false;
  const auto* arr = node->as_array();
  const std::string expected = fmt::format("an array of two numbers {}", what);
  if (!arr) loader_.fail_type(key(k), *node, expected);
  if (arr->size() != 2)
    loader_.fail(key(k), node, fmt::format("has {} element{}: expected {}", arr->size(), arr->size() == 1 ? "" : "s", expected));
  double v[2];
  for (std::size_t i = 0; i < 2; ++i) {
    const auto* e = arr->get(i);
    if (const auto* n = e->as_integer())
      v[i] = static_cast<double>(n->get());
    else if (const auto* f = e->as_floating_point())
      v[i] = f->get();
    else
      loader_.fail(key(k), node, fmt::format("has {} as element {}: expected {}", type_name(*e), i + 1, expected));
    if (!std::isfinite(v[i])) loader_.fail(key(k), node, "is not allowed: expected finite numbers " + std::string(what));
  }
  a = v[0];
  b = v[1];
  return true;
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
  const auto section = [&](std::string_view name) -> const toml::node* { return root.get(name); };

  // Unknown top-level keys: sections only.
  for (const auto& [k, v] : root) {
    const auto name = k.str();
    std::vector<std::string_view> names;
    for (const auto& s : schema()) names.push_back(s.name);
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    const std::string hint = suggest("", name, names);
    std::vector<std::string> known(names.begin(), names.end());
    throw InputError(fmt::format("{}: unknown key `{}` (= {}){} The sections are: {}", where(name, &v), name,
                                 render(v), hint.empty() ? "." : fmt::format("; did you mean `{}`?", hint),
                                 join(known)));
  }
  const auto keys_of = [](std::string_view name) {
    for (const auto& s : schema())
      if (s.name == name) return s.keys;
    return std::vector<std::string_view>{};
  };

  {
    Section s(*this, "cell", section("cell"), keys_of("cell"));
    s.number("width", scene.cell.width, kPositive, "m");
    s.number("height", scene.cell.height, kPositive, "m");
  }
  {
    auto& g = scene.grains;
    Section s(*this, "grains", section("grains"), keys_of("grains"));
    s.number("packing_fraction", g.packing_fraction, Bound{0, false, kMaxPackingFraction, true}, {},
             "above about 0.84 (random close packing of the mixture) the grains cannot be packed");
    double a = 0, b = 0;
    if (s.pair("diameters", a, b, "[small, large] in m")) {
      if (!(a > 0 && b > 0)) fail(s.key("diameters"), s.get("diameters"), "is out of range: both diameters must be > 0 (m)");
      if (!(a <= b))
        fail(s.key("diameters"), s.get("diameters"), "is not allowed: the small diameter comes first, so it must be <= the large one");
      g.diameters = {a, b};
    }
    if (s.pair("number_ratio", a, b, "[N_small, N_large]")) {
      if (!(a >= 0 && b >= 0)) fail(s.key("number_ratio"), s.get("number_ratio"), "is out of range: both must be >= 0");
      if (a == 0 && b == 0) fail(s.key("number_ratio"), s.get("number_ratio"), "is not allowed: at least one must be > 0");
      g.number_ratio = {a, b};
    }
    s.number("thickness", g.thickness, kPositive, "m");
    s.string("material", g.material);
    long long seed = static_cast<long long>(g.seed);
    s.integer("seed", seed, 0, std::numeric_limits<long long>::max());
    g.seed = static_cast<std::uint64_t>(seed);
    s.string("file", g.file);
  }
  {
    auto& in = scene.intruder;
    Section s(*this, "intruder", section("intruder"), keys_of("intruder"));
    s.boolean("enabled", in.enabled);
    s.number("diameter", in.diameter, kPositive, "m");
    s.number("thickness", in.thickness, kPositive, "m");
    s.string("material", in.material);
    double a = 0, b = 0;
    if (s.pair("start", a, b, "[x, y] in m")) in.start = {a, b};
    if (s.pair("end", a, b, "[x, y] in m")) in.end = {a, b};
    s.number("speed", in.speed, kPositive, "m/s");
  }
  {
    Section s(*this, "walls", section("walls"), keys_of("walls"));
    s.string("material", scene.walls.material);
  }
  {
    // Material names are free, so [materials] is read by hand, each entry as a Section.
    const auto* node = section("materials");
    if (node && !node->is_table()) fail_type("materials", *node, "a table of named materials [materials.NAME]");
    if (node) {
      for (const auto& [k, v] : *node->as_table()) {
        const std::string name(k.str());
        const std::string prefix = "materials." + toml_key(name);
        const std::vector<std::string_view> fields(std::begin(kMaterialKeys), std::end(kMaterialKeys));
        Section s(*this, prefix, &v, fields, "a table with youngs_modulus, poisson_ratio, density");
        const bool builtin = scene.materials.count(name) > 0 &&
                             std::find(std::begin(kBuiltinMaterials), std::end(kBuiltinMaterials), name) !=
                                 std::end(kBuiltinMaterials);
        if (!builtin) {
          std::vector<std::string> missing;
          for (const auto f : fields)
            if (!s.get(f)) missing.emplace_back(f);
          if (!missing.empty())
            throw InputError(fmt::format(
                "{}: `{}` = {} is a new material, so it needs all of youngs_modulus, poisson_ratio, density; "
                "missing: {} (only the built-in polyurethane, steel and glass have defaults)",
                where(prefix, &v), prefix, render(v), join(missing)));
        }
        Material m = builtin ? scene.materials.at(name) : Material{};
        s.number("youngs_modulus", m.youngs_modulus, kPositive, "Pa");
        s.number("poisson_ratio", m.poisson_ratio, Bound{-1, false, 0.5, true});
        s.number("density", m.density, kPositive, "kg/m^3");
        scene.materials[name] = m;
      }
    }
  }
  {
    Section s(*this, "contacts", section("contacts"), keys_of("contacts"));
    const auto pair_contact = [&](std::string_view name, PairContact& pc) {
      Section p(*this, s.key(name), s.get(name), {"restitution", "friction"},
                "a table { restitution = ..., friction = ... }");
      p.number("restitution", pc.restitution, Bound{0, false, 1, true});
      p.number("friction", pc.friction, kNonNegative);
    };
    pair_contact("grain_grain", scene.contacts.grain_grain);
    pair_contact("grain_intruder", scene.contacts.grain_intruder);
    pair_contact("grain_wall", scene.contacts.grain_wall);
  }
  {
    auto& b = scene.basal;
    Section s(*this, "basal", section("basal"), keys_of("basal"));
    s.number("grain_dynamic", b.grain_dynamic, kNonNegative);
    s.number("grain_static", b.grain_static, kNonNegative);
    s.number("intruder_dynamic", b.intruder_dynamic, kNonNegative);
    s.number("threshold_speed", b.threshold_speed, kPositive, "m/s");
    s.number("gravity", b.gravity, kPositive, "m/s^2");
    s.number("scale", b.scale, kNonNegative, {}, "0 turns basal friction off");
    const int rule = s.choice("rule", kBasalRuleNames);
    if (rule >= 0) b.rule = static_cast<BasalRule>(rule);
    s.number("creep_time", b.creep_time, kPositive, "s");
  }
  {
    auto& r = scene.run;
    Section s(*this, "run", section("run"), keys_of("run"));
    s.number_or_word("dt", r.dt, "auto", "s", "a safety factor times the smallest Rayleigh time");
    s.number("dt_safety", r.dt_safety, Bound{0, false, 1, true});
    s.number_or_word("duration", r.duration, "travel", "s after relaxation", "until the intruder reaches its end");
    s.number("relax_time", r.relax_time, kNonNegative, "s");
    long long threads = r.threads;
    s.integer("threads", threads, 0, std::numeric_limits<int>::max());
    r.threads = static_cast<int>(threads);
    s.number("frame_interval", r.frame_interval, kPositive, "s");
    s.number("drag_interval", r.drag_interval, kPositive, "s");
    s.number("skin", r.skin, kPositive, "m");
    s.number("max_overlap", r.max_overlap, Bound{0, false, 1, false}, "fraction of the smaller radius");
  }
  {
    auto& sp = scene.speed;
    Section s(*this, "speed", section("speed"), keys_of("speed"));
    s.boolean("sleep", sp.sleep);
    s.number("sleep_speed", sp.sleep_speed, kNonNegative, "m/s", "0 sleeps only grains exactly at rest");
    s.number("sleep_delay", sp.sleep_delay, kNonNegative, "s");
    s.number("sleep_creep_speed", sp.sleep_creep_speed, kNonNegative, "m/s", "0 sleeps only grains without contact force");
    s.boolean("skin_rebuild", sp.skin_rebuild);
    s.boolean("frictionless_skip", sp.frictionless_skip);
    s.boolean("basal_skip", sp.basal_skip);
    s.boolean("frame_skip", sp.frame_skip);
  }
  {
    auto& o = scene.output;
    Section s(*this, "output", section("output"), keys_of("output"));
    s.boolean("frames", o.frames);
    s.boolean("contacts", o.contacts);
    s.boolean("events", o.events);
  }

  // Checks across keys. A key that was not given is reported with its default value.
  const auto node_at = [&](std::string_view dotted) -> const toml::node* { return root.at_path(dotted).node(); };
  std::vector<std::string> defined;
  for (const auto& [name, m] : scene.materials) defined.push_back(name);
  for (const auto& [key, name] : {std::pair<std::string, std::string>{"grains.material", scene.grains.material},
                                  {"intruder.material", scene.intruder.material},
                                  {"walls.material", scene.walls.material}}) {
    if (scene.materials.count(name)) continue;
    fail(key, node_at(key),
         fmt::format("is not a defined material; defined: {} (define it in a [materials.{}] table with "
                     "youngs_modulus, poisson_ratio, density)",
                     join(defined), toml_key(name)),
         quote(name));
  }

  const auto& in = scene.intruder;
  if (in.start == in.end)
    fail("intruder.end", node_at("intruder.end"), "is not allowed: it equals intruder.start, so the intruder would not move",
         format_pair(in.end.x(), in.end.y()));
  if (in.enabled) {
    // The whole intruder must be inside the side walls at both ends of its path.
    const double r = 0.5 * in.diameter;
    const double max_x = 0.5 * scene.cell.width - r;
    const double max_y = 0.5 * scene.cell.height - r;
    for (const auto& [key, p] : {std::pair<std::string, Eigen::Vector2d>{"intruder.start", in.start}, {"intruder.end", in.end}}) {
      if (std::fabs(p.x()) < max_x && std::fabs(p.y()) < max_y) continue;  // strictly: not touching a wall
      const std::string limits = max_x <= 0 || max_y <= 0
                                     ? "the intruder is wider than the cell"
                                     : fmt::format("need |x| < {:.6g} and |y| < {:.6g}", max_x, max_y);
      fail(key, node_at(key),
           fmt::format("puts the intruder (diameter {} m) outside the {} x {} m cell centred at the origin: {} "
                       "(move intruder.start/end or enlarge the cell)",
                       format_number(in.diameter), format_number(scene.cell.width), format_number(scene.cell.height), limits),
           format_pair(p.x(), p.y()));
    }
  }

  if (!scene.grains.file.empty()) {
    const auto path = resolve_grain_file(scene);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
      fail("grains.file", node_at("grains.file"),
           fmt::format("is not allowed: no such file `{}` (a relative path is taken from the scene file's folder)",
                       path.string()),
           quote(scene.grains.file));
  }
  return scene;
}

// ---------------------------------------------------------------------------------------
// Writing: one "key = value   # comment" line, the comments aligned in one column.

void line(std::string& out, const std::string& kv, std::string_view comment = {}) {
  out += kv;
  if (!comment.empty()) {
    constexpr std::size_t kColumn = 31;
    out += std::string(kv.size() + 1 < kColumn ? kColumn - kv.size() - 1 : 1, ' ');
    out += "# ";
    out += comment;
  }
  out += '\n';
}

std::string kv(std::string_view key, const std::string& value) { return fmt::format("{} = {}", key, value); }
std::string num(double v) { return format_number(v); }
std::string boolean(bool v) { return v ? "true" : "false"; }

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

std::string scene_to_toml(const Scene& s) {
  std::string out;
  out += "# chainscope scene, resolved: every key with the value in force (defaults filled in).\n";
  out += "# Units are SI (m, kg, s, Pa).\n\n";

  out += "[cell]\n";
  line(out, kv("width", num(s.cell.width)), "L_x, m; the cell is centred at the origin");
  line(out, kv("height", num(s.cell.height)), "L_y");

  const auto& g = s.grains;
  out += "\n[grains]\n";
  line(out, kv("packing_fraction", num(g.packing_fraction)));
  line(out, kv("diameters", format_pair(g.diameters[0], g.diameters[1])), "small, large");
  line(out, kv("number_ratio", format_pair(g.number_ratio[0], g.number_ratio[1])), "N_small : N_large");
  line(out, kv("thickness", num(g.thickness)));
  line(out, kv("material", quote(g.material)));
  line(out, kv("seed", fmt::format("{}", g.seed)));
  line(out, kv("file", quote(g.file)), "CSV \"x,y,r[,vx,vy,omega]\" (header line), relative to the scene file; replaces packing");

  const auto& in = s.intruder;
  out += "\n[intruder]\n";
  line(out, kv("enabled", boolean(in.enabled)));
  line(out, kv("diameter", num(in.diameter)));
  line(out, kv("thickness", num(in.thickness)));
  line(out, kv("material", quote(in.material)));
  line(out, kv("start", format_pair(in.start.x(), in.start.y())));
  line(out, kv("end", format_pair(in.end.x(), in.end.y())));
  line(out, kv("speed", num(in.speed)), "V0, m/s");

  out += "\n[walls]\n";
  line(out, kv("material", quote(s.walls.material)));

  // Built-in materials first (polyurethane, steel, glass), then the scene's own
  // alphabetically.
  std::vector<std::string> names;
  for (const auto b : kBuiltinMaterials)
    if (s.materials.count(std::string(b))) names.emplace_back(b);
  for (const auto& [name, m] : s.materials)
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  out += "\n";
  for (const auto& name : names) {
    const auto& m = s.materials.at(name);
    out += fmt::format("[materials.{}]\n", toml_key(name));
    line(out, kv("youngs_modulus", num(m.youngs_modulus)), "E, Pa");
    line(out, kv("poisson_ratio", num(m.poisson_ratio)), "nu");
    line(out, kv("density", num(m.density)), "rho, kg/m^3");
  }

  const auto pair_contact = [](const PairContact& pc) {
    return fmt::format("{{ restitution = {}, friction = {} }}", num(pc.restitution), num(pc.friction));
  };
  out += "\n";
  line(out, "[contacts]", "restitution in (0, 1], friction >= 0");
  line(out, kv("grain_grain", pair_contact(s.contacts.grain_grain)));
  line(out, kv("grain_intruder", pair_contact(s.contacts.grain_intruder)));
  line(out, kv("grain_wall", pair_contact(s.contacts.grain_wall)));

  const auto& b = s.basal;
  out += "\n[basal]\n";
  line(out, kv("grain_dynamic", num(b.grain_dynamic)), "mu_d");
  line(out, kv("grain_static", num(b.grain_static)), "mu_s");
  line(out, kv("intruder_dynamic", num(b.intruder_dynamic)), "mu_iw (reported, not in F_D)");
  line(out, kv("threshold_speed", num(b.threshold_speed)), "v', m/s");
  line(out, kv("gravity", num(b.gravity)), "m/s^2");
  line(out, kv("scale", num(b.scale)), "multiplies the three coefficients; 0 turns basal friction off");
  line(out, kv("rule", quote(std::string(basal_rule_name(b.rule)))),
       "below v': \"coulomb\" (held while |F_c| <= mu_s m g), \"stop\" (the study's words), \"creep\"");
  line(out, kv("creep_time", num(b.creep_time)), "s, \"creep\": a grain below v' moves at (F_c + F_b) creep_time / m");

  const auto& r = s.run;
  out += "\n[run]\n";
  line(out, kv("dt", r.dt ? num(*r.dt) : quote("auto")), "seconds, or \"auto\"");
  line(out, kv("dt_safety", num(r.dt_safety)), "\"auto\": this factor times the smallest Rayleigh time");
  line(out, kv("duration", r.duration ? num(*r.duration) : quote("travel")),
       "seconds after relaxation, or \"travel\": until the intruder reaches end");
  line(out, kv("relax_time", num(r.relax_time)), "generated packings only: settle with the intruder at rest");
  line(out, kv("threads", fmt::format("{}", r.threads)), "0: all cores");
  line(out, kv("frame_interval", num(r.frame_interval)), "seconds between stored frames");
  line(out, kv("drag_interval", num(r.drag_interval)), "seconds between drag samples");
  line(out, kv("skin", num(r.skin)), "m, Verlet skin of the neighbour list");
  line(out, kv("max_overlap", num(r.max_overlap)), "stop the run above this overlap / smaller radius");

  const auto& sp = s.speed;
  out += "\n";
  line(out, "[speed]", "the skips of docs/performance.md; each can be turned off for comparison");
  line(out, kv("sleep", boolean(sp.sleep)), "held, still grains with still neighbours are not integrated");
  line(out, kv("sleep_speed", num(sp.sleep_speed)), "m/s, rim speed |omega| r (and |torque| r delay / I) of a still grain");
  line(out, kv("sleep_delay", num(sp.sleep_delay)), "s a grain stays still before it falls asleep");
  line(out, kv("sleep_creep_speed", num(sp.sleep_creep_speed)),
       "m/s, \"stop\"/\"creep\": mean creep speed |F_c| creep_time / m of a still grain");
  line(out, kv("skin_rebuild", boolean(sp.skin_rebuild)), "false: rebuild the neighbour list every step");
  line(out, kv("frictionless_skip", boolean(sp.frictionless_skip)), "no tangential work for frictionless pairs");
  line(out, kv("basal_skip", boolean(sp.basal_skip)), "no basal work when basal.scale = 0");
  line(out, kv("frame_skip", boolean(sp.frame_skip)), "false: record forces and build a frame every step");

  const auto& o = s.output;
  out += "\n[output]\n";
  line(out, kv("frames", boolean(o.frames)));
  line(out, kv("contacts", boolean(o.contacts)));
  line(out, kv("events", boolean(o.events)));
  return out;
}

}  // namespace chainscope::sim
