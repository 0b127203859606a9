// The scene schema (docs/scene.md, section 2) drives everything: every key's default is in
// the default Scene, every key round-trips through the printed scene, every number's range
// is enforced with the range in the message, and the docs' key table is the generated one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/folder_test.hpp"
#include "sim/model/errors.hpp"
#include "sim/scene/scene_key_table.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/scene/scene_schema.hpp"
#include "sim/scene/toml_text.hpp"

namespace chainscope::sim {
namespace {

namespace fs = std::filesystem;

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// materials.NAME.x is checked on steel.
constexpr std::string_view kMaterial = "steel";

std::string concrete_name(const SceneKey& key) {
  std::string name(key.name());
  if (const auto at = name.find(".NAME."); at != std::string::npos) name.replace(at + 1, 4, kMaterial);
  return name;
}
std::string_view material_of(const SceneKey& key) {
  return std::holds_alternative<MaterialNumber>(key.kind) ? kMaterial : std::string_view{};
}

// A number inside `bound`, other than `v`.
double other_number(double v, const Bound& bound) {
  for (const double c : {1.5 * v, 0.5 * v, 1.0, 0.5, 2.0})
    if (c != v && bound.contains(c)) return c;
  ADD_FAILURE() << "no other number in " << bound.text();
  return v;
}

// A valid value of `key`, as TOML text, other than its default. grains.file names
// "grains.csv", which the tests create.
std::string other_value(const SceneKey& key) {
  const Scene defaults;
  return std::visit(
      Overloaded{
          [&](const Number& k) { return format_number(other_number(k.fallback, k.bound)); },
          [&](const MaterialNumber& k) {
            return format_number(other_number(defaults.material(std::string(kMaterial)).*k.member, k.bound));
          },
          [&](const NumberOrWord& k) { return k.fallback ? quote(k.word) : format_number(12.5); },
          [&]<class T>(const Integer<T>& k) { return std::to_string(k.fallback + 3); },
          [&](const Flag& k) { return std::string(k.fallback ? "false" : "true"); },
          [&](const Text&) { return quote("grains.csv"); },
          [&](const MaterialName& k) { return quote(k.fallback == "glass" ? "steel" : "glass"); },
          [&]<class E>(const Choice<E>& k) {
            return quote(k.words[(static_cast<std::size_t>(k.fallback) + 1) % k.words.size()]);
          },
          [&]<class T>(const Pair<T>& k) { return format_pair(0.5 * k.fallback[0], 0.5 * k.fallback[1]); },
      },
      key.kind);
}

class SceneSchema : public chainscope::testing::FolderTest {
 protected:
  void SetUp() override {
    FolderTest::SetUp();
    std::ofstream(dir_ / "grains.csv") << "x,y,r\n0,0,0.002\n";
  }

  Scene load(std::string_view text, const std::vector<std::string>& overrides = {}) const {
    return load_scene_string(text, "test.toml", dir_, overrides);
  }
};

// Every key's value in `a` and `b`, by the schema, and the same materials.
void expect_same_by_schema(const Scene& a, const Scene& b) {
  ASSERT_EQ(material_names(a), material_names(b));
  for (const auto& key : scene_keys()) {
    if (std::holds_alternative<MaterialNumber>(key.kind)) {
      for (const auto& m : material_names(a)) EXPECT_EQ(value_text(key, a, m), value_text(key, b, m)) << key.name() << " of " << m;
    } else {
      EXPECT_EQ(value_text(key, a), value_text(key, b)) << key.name();
    }
  }
}

TEST_F(SceneSchema, TheDefaultSceneHoldsEveryDefaultOfTheTable) {
  const Scene s;
  for (const auto& key : scene_keys()) {
    std::visit(Overloaded{
                   [&](const MaterialNumber& k) {
                     for (const auto& m : builtin_materials())
                       EXPECT_EQ(s.material(std::string(m.name)).*k.member, m.value.*k.member) << key.name();
                   },
                   [&]<class T>(const Pair<T>& k) {
                     EXPECT_EQ(k.field.get(s)[0], k.fallback[0]) << key.name();
                     EXPECT_EQ(k.field.get(s)[1], k.fallback[1]) << key.name();
                   },
                   [&](const auto& k) { EXPECT_TRUE(k.field.get(s) == k.fallback) << key.name(); },
               },
               key.kind);
  }
  EXPECT_EQ(s.materials.size(), builtin_materials().size());
  // An empty file is the default scene.
  expect_same_by_schema(load(""), s);
}

TEST_F(SceneSchema, EveryKeyIsReadAndRoundTripsThroughThePrintedScene) {
  const Scene defaults;
  for (const auto& key : scene_keys()) {
    SCOPED_TRACE(std::string(key.name()));
    const std::string name = concrete_name(key), value = other_value(key);
    ASSERT_NE(value, value_text(key, defaults, material_of(key)));
    const Scene changed = load("", {name + "=" + value});
    EXPECT_EQ(value_text(key, changed, material_of(key)), value);
    const std::string text = scene_to_toml(changed);
    const Scene back = load(text);
    expect_same_by_schema(back, changed);
    EXPECT_EQ(scene_to_toml(back), text);
  }
}

TEST_F(SceneSchema, EveryNumberRangeIsEnforcedWithTheKeyAndTheRangeInTheMessage) {
  int checked = 0;
  for (const auto& key : scene_keys()) {
    const Bound* bound = nullptr;
    if (const auto* k = std::get_if<Number>(&key.kind)) bound = &k->bound;
    if (const auto* k = std::get_if<MaterialNumber>(&key.kind)) bound = &k->bound;
    if (!bound) continue;
    const std::string name = concrete_name(key);
    std::vector<double> outside;
    if (std::isfinite(bound->lo)) outside.push_back(bound->lo_closed ? bound->lo - 1 : bound->lo);
    if (std::isfinite(bound->hi)) outside.push_back(bound->hi_closed ? bound->hi + 1 : bound->hi);
    ASSERT_FALSE(outside.empty()) << name << " has no range";
    for (const double v : outside) {
      SCOPED_TRACE(name + " = " + format_number(v));
      try {
        (void)load("", {fmt::format("{}={}", name, format_number(v))});
        ADD_FAILURE() << "accepted";
      } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("`" + name + "`"), std::string::npos) << what;
        EXPECT_NE(what.find("must be " + bound->text()), std::string::npos) << what;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 30);
}

TEST_F(SceneSchema, EveryKeyHasHelpAndTheComment) {
  for (const auto& key : scene_keys()) {
    EXPECT_FALSE(key.help.empty()) << key.name();
    EXPECT_TRUE(find_scene_key(key.name()) == &key) << key.name() << " is in the table twice";
  }
}

// docs/scene.md, section 2, holds the table `chainscope scene --keys-markdown` prints.
TEST_F(SceneSchema, DocsKeyTableIsTheGeneratedOne) {
  std::ifstream in(fs::path(CHAINSCOPE_SOURCE_DIR) / "docs" / "scene.md");
  ASSERT_TRUE(in) << "docs/scene.md";
  std::string line, table;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.starts_with("| name |")) inside = true;
    if (inside && !line.starts_with("|")) break;
    if (inside) table += line + "\n";
  }
  EXPECT_EQ(table, scene_key_table_markdown())
      << "docs/scene.md, section 2, differs from the schema: replace its key table with the output of "
         "`chainscope scene --keys-markdown`";
}

}  // namespace
}  // namespace chainscope::sim
