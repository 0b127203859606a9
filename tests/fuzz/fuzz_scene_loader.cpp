// libFuzzer target: the scene loader with `--set` overrides (sim/scene/scene_loader.hpp), as
// `chainscope simulate|scene SCENE.toml --set KEY=VALUE...` calls it (docs/scene.md, section 1).
//
// Input: TOML text, optionally followed by a line `#--set`; each line after it is one
// KEY=VALUE override (at most kMaxOverrides). InputError is the documented answer to a bad
// scene; any other exception, a crash or a sanitizer report is a finding. A scene that loads
// must also survive the documented round trip: scene_to_toml of it loads again and gives
// the same text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "sim/model/errors.hpp"
#include "sim/scene/scene_loader.hpp"

namespace {

constexpr std::string_view kSeparator = "\n#--set\n";
constexpr std::size_t kMaxOverrides = 8;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace chainscope::sim;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::string_view toml_text = input;
  std::vector<std::string> overrides;
  if (const auto sep = input.find(kSeparator); sep != std::string_view::npos) {
    toml_text = input.substr(0, sep + 1);
    std::string_view rest = input.substr(sep + kSeparator.size());
    while (!rest.empty() && overrides.size() < kMaxOverrides) {
      const auto nl = rest.find('\n');
      const std::string_view line = rest.substr(0, nl);
      if (!line.empty()) overrides.emplace_back(line);
      if (nl == std::string_view::npos) break;
      rest.remove_prefix(nl + 1);
    }
  }
  Scene scene;
  try {
    scene = load_scene_string(toml_text, "fuzz.toml", {}, overrides);
  } catch (const InputError&) {
    return 0;
  }
  const std::string resolved = scene_to_toml(scene);
  std::string again;
  try {
    again = scene_to_toml(load_scene_string(resolved, "resolved.toml", {}, {}));
  } catch (const InputError& e) {
    std::fprintf(stderr, "the resolved scene does not load again: %s\n--- resolved scene:\n%s\n", e.what(),
                 resolved.c_str());
    std::abort();
  }
  if (again != resolved) {
    std::fprintf(stderr, "the resolved scene changes on a round trip:\n--- first:\n%s\n--- second:\n%s\n",
                 resolved.c_str(), again.c_str());
    std::abort();
  }
  return 0;
}
