#include "apps/sweep_plan.hpp"

#include <fmt/core.h>
#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <numeric>
#include <sstream>

#include "sim/model/errors.hpp"
#include "sim/packing.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/time_step.hpp"

namespace chainscope::apps {

namespace {

namespace fs = std::filesystem;

constexpr const char* kSweepKeys[] = {"scene", "seeds", "first_seed", "threads", "set", "vary"};

std::string read_text(const fs::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw sim::InputError(fmt::format("{}: cannot read {}", what, path.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A TOML value as TOML text, as `--set KEY=VALUE` takes it; a float in its shortest form
// that reads back to the same double (0.008, not toml++'s 0.0080000000000000002).
std::string toml_text(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) {
    std::string s = fmt::format("{}", f->get());
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // still a float in TOML
    return s;
  }
  if (const auto* a = node.as_array()) {
    std::string s = "[";
    for (std::size_t k = 0; k < a->size(); ++k) s += (k ? ", " : "") + toml_text(*a->get(k));
    return s + "]";
  }
  std::ostringstream s;
  node.visit([&](const auto& v) { s << v; });
  return s.str();
}

// The leaves of a table with their dotted keys: `"run.duration" = 1` and `[set.run]
// duration = 1` both give run.duration.
void flatten(const toml::table& t, const std::string& prefix, std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table())
      flatten(*sub, key, out);
    else
      out.emplace_back(key, &v);
  }
}

std::int64_t positive_integer(const toml::table& root, const char* key, std::int64_t fallback, const fs::path& file) {
  const toml::node* n = root.get(key);
  if (!n) return fallback;
  const auto v = n->value<std::int64_t>();
  if (!n->is_integer() || !v || *v < 1)
    throw sim::InputError(fmt::format("{}: `{} = {}`: give a whole number of at least 1", file.string(), key, toml_text(*n)));
  return *v;
}

// A value in a folder name: letters, digits and . + - kept, the rest '_'.
std::string folder_text(const std::string& text) {
  std::string s;
  for (const char c : text) {
    if (c == '"' || c == ' ') continue;
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '+' || c == '-';
    s.push_back(keep ? c : '_');
  }
  return s;
}

std::size_t grains_of(const sim::Scene& scene) {
  if (scene.grains.file.empty()) {
    const sim::GrainCounts c = sim::grain_counts(scene);
    return static_cast<std::size_t>(c.small + c.large);
  }
  std::ifstream in(sim::resolve_grain_file(scene));
  return static_cast<std::size_t>(std::max<std::ptrdiff_t>(
      0, std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n') - 1));
}

}  // namespace

double estimated_run_cost(const sim::Scene& s) {
  const double small_r = 0.5 * std::min(s.grains.diameters[0], s.grains.diameters[1]);
  const double dt = sim::resolve_time_step(s, small_r);
  const double duration =
      s.run.duration ? *s.run.duration : (s.intruder.end - s.intruder.start).norm() / s.intruder.speed;
  return static_cast<double>(grains_of(s)) * (s.run.relax_time + duration) / dt;
}

namespace {

// The base scene: a scene file, relative to the sweep file, or the base case.
void read_base_scene(const toml::table& root, const fs::path& file, SweepPlan& plan) {
  const toml::node* s = root.get("scene");
  if (!s) {
    plan.scene_origin = "the base case";
    return;
  }
  if (!s->is_string())
    throw sim::InputError(fmt::format("{}: `scene = {}`: give the scene file's name as a string", file.string(),
                                      toml_text(*s)));
  fs::path scene = s->value<std::string>().value();
  if (scene.is_relative()) scene = file.parent_path() / scene;
  plan.scene_toml = read_text(scene, fmt::format("{}: scene", file.string()));
  plan.scene_origin = scene.string();
  plan.scene_dir = fs::absolute(scene).parent_path();
}

// The cases: every pick of one value from each list, the first key slowest.
std::vector<SweepCase> product_of(const std::vector<std::string>& keys, const std::vector<std::vector<std::string>>& lists,
                                  const std::vector<std::string>& base) {
  std::size_t count = 1;
  for (const auto& l : lists) count *= l.size();
  std::vector<SweepCase> cases;
  for (std::size_t c = 0; c < count; ++c) {
    SweepCase sc;
    sc.overrides = base;
    std::vector<std::size_t> pick(lists.size());
    for (std::size_t k = lists.size(), rest = c; k-- > 0; rest /= lists[k].size()) pick[k] = rest % lists[k].size();
    for (std::size_t k = 0; k < lists.size(); ++k) {
      const std::string& value = lists[k][pick[k]];
      sc.values.push_back(value);
      sc.overrides.push_back(keys[k] + "=" + value);
      sc.name += (k ? "__" : "") + keys[k] + "=" + folder_text(value);
    }
    if (sc.name.empty()) sc.name = "base";
    cases.push_back(std::move(sc));
  }
  return cases;
}

// Every run of the cases: its folder, overrides and resolved scene, checked now, so that a
// bad value fails before anything runs.
void add_runs(SweepPlan& plan) {
  for (std::size_t c = 0; c < plan.cases.size(); ++c)
    for (int k = 0; k < plan.seeds; ++k) {
      SweepRun r;
      r.case_index = c;
      r.seed = plan.first_seed + static_cast<std::uint64_t>(k);
      r.folder = fs::path(plan.cases[c].name) / fmt::format("seed-{}", r.seed);
      r.overrides = plan.cases[c].overrides;
      r.overrides.push_back(fmt::format("grains.seed={}", r.seed));
      try {
        const sim::Scene scene = sim::load_scene_string(plan.scene_toml, plan.scene_origin, plan.scene_dir, r.overrides);
        r.scene_toml = sim::scene_to_toml(scene);
        r.cost = estimated_run_cost(scene);
      } catch (const sim::InputError& e) {
        throw sim::InputError(fmt::format("{}: case {}: {}", plan.file.string(), plan.cases[c].name, e.what()));
      }
      plan.runs.push_back(std::move(r));
    }
}

}  // namespace

SweepPlan load_sweep(const fs::path& file) {
  SweepPlan plan;
  plan.file = file;
  const std::string text = read_text(file, "sweep");
  toml::table root;
  try {
    root = toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw sim::InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", file.string(), e.source().begin.line,
                                      e.source().begin.column, e.description()));
  }
  for (const auto& [k, v] : root)
    if (std::find(std::begin(kSweepKeys), std::end(kSweepKeys), k.str()) == std::end(kSweepKeys))
      throw sim::InputError(fmt::format("{}: unknown key `{}`; a sweep file has scene, seeds, first_seed, threads, "
                                        "[set] and [vary]",
                                        file.string(), k.str()));
  read_base_scene(root, file, plan);
  plan.seeds = static_cast<int>(positive_integer(root, "seeds", 1, file));
  plan.first_seed = static_cast<std::uint64_t>(positive_integer(root, "first_seed", 1, file));
  plan.threads = static_cast<int>(positive_integer(root, "threads", 1, file));

  std::vector<std::pair<std::string, const toml::node*>> set, vary;
  for (const auto& [name, out] : {std::pair{"set", &set}, std::pair{"vary", &vary}}) {
    const toml::node* n = root.get(name);
    if (!n) continue;
    if (!n->is_table())
      throw sim::InputError(fmt::format("{}: `{}` must be a table ([{}] with KEY = VALUE lines)", file.string(), name, name));
    flatten(*n->as_table(), "", *out);
  }
  std::vector<std::string> base;
  for (const auto& [key, v] : set) {
    if (key == "grains.seed")
      throw sim::InputError(fmt::format("{}: [set] grains.seed: the seeds are `seeds` and `first_seed`", file.string()));
    base.push_back(key + "=" + toml_text(*v));
  }
  std::vector<std::vector<std::string>> lists;
  for (const auto& [key, v] : vary) {
    if (key == "grains.seed")
      throw sim::InputError(fmt::format("{}: [vary] grains.seed: the seeds are `seeds` and `first_seed`", file.string()));
    const toml::array* a = v->as_array();
    if (!a || a->empty())
      throw sim::InputError(fmt::format("{}: [vary] {} = {}: give a list of one value or more, e.g. {} = [0.1, 0.2]",
                                        file.string(), key, toml_text(*v), key));
    plan.keys.push_back(key);
    lists.emplace_back();
    for (const auto& item : *a) lists.back().push_back(toml_text(item));
  }
  plan.cases = product_of(plan.keys, lists, base);
  add_runs(plan);
  return plan;
}

std::vector<std::size_t> longest_first(const SweepPlan& plan) {
  std::vector<std::size_t> order(plan.runs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return plan.runs[a].cost > plan.runs[b].cost; });
  return order;
}

}  // namespace chainscope::apps
