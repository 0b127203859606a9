// The resolved scene's defaults (sim/scene/scene.hpp): each key's default from its row of the
// schema (sim/scene/scene_schema.cpp), and the built-in materials.
#include "sim/scene/scene.hpp"

#include <type_traits>

#include "sim/scene/scene_schema.hpp"

namespace chainscope::sim {
namespace {

template <class Kind>
void set_default(const Kind& k, Scene& s) {
  using T = std::remove_cvref_t<decltype(k.field.get(s))>;
  k.field.ref(s) = T(k.fallback);
}

template <class T>
void set_default(const Pair<T>& k, Scene& s) {
  auto& v = k.field.ref(s);
  v[0] = k.fallback[0];
  v[1] = k.fallback[1];
}

void set_default(const MaterialNumber&, Scene&) {}  // the built-in materials, below

}  // namespace

Scene::Scene() {
  for (const auto& key : scene_keys()) std::visit([&](const auto& k) { set_default(k, *this); }, key.kind);
  for (const auto& m : builtin_materials()) materials.emplace(std::string(m.name), m.value);
}

}  // namespace chainscope::sim
