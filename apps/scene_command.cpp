// `chainscope scene [SCENE.toml] [--set KEY=VALUE]...`: print the resolved scene, every key
// with the value in force, as TOML that `simulate` accepts back. Lets a user check what a
// file plus overrides means before spending a run on it.
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "demo_scene.hpp"
#include "sim/model/errors.hpp"
#include "sim/scene/scene_key_table.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/simulation.hpp"

namespace chainscope::apps {

void add_scene_command(CLI::App& app) {
  struct Options {
    std::string scene_file;
    std::vector<std::string> overrides;
    std::string pack;
    bool keys_markdown = false;
  };
  auto opts = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "scene", "Print the resolved scene (every key, defaults filled in, overrides applied) as TOML");
  cmd->footer(
      "Without SCENE.toml, prints the built-in demo scene (data/scenes/demo.toml).\n"
      "Examples:\n"
      "  chainscope scene data/scenes/base_case.toml\n"
      "  chainscope scene --set basal.scale=0.1 --set run.dt=auto\n"
      "  chainscope scene my.toml --set intruder.start=[-0.1,0] > resolved.toml");
  cmd->add_option("scene", opts->scene_file, "Scene file (TOML); keys left out take the reference values")
      ->type_name("SCENE.toml");
  cmd->add_option("--set", opts->overrides,
                  "Override a key, e.g. basal.scale=0.1; VALUE is TOML, a bare word is a string (auto, travel, "
                  "steel). Repeatable; checked like the file")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);  // one KEY=VALUE per --set, so a scene file after it stays positional
  cmd->add_option("--pack", opts->pack,
                  "Also pack and relax the scene's grains and write them as a grain file (x,y,r,vx,vy,omega), "
                  "e.g. to start other runs or other codes from the same packing")
      ->type_name("FILE.csv");
  cmd->add_flag("--keys-markdown", opts->keys_markdown,
                "Print the table of every scene key (type, default, allowed values, unit, meaning) as Markdown, "
                "as in docs/scene.md, section 2, and exit");
  cmd->callback([opts] {
    if (opts->keys_markdown) {
      fmt::print("{}", sim::scene_key_table_markdown());
      return;
    }
    const sim::Scene scene =
        opts->scene_file.empty()
            ? sim::load_scene_string(kDemoSceneToml, "built-in demo scene", {}, opts->overrides)
            : sim::load_scene_file(opts->scene_file, opts->overrides);
    if (opts->pack.empty()) {
      fmt::print("{}", sim::scene_to_toml(scene));
      return;
    }
    if (std::filesystem::exists(opts->pack))
      throw sim::InputError(fmt::format("--pack {}: exists; give a new file name", opts->pack));
    sim::Simulation s(scene, sim::scene_to_toml(scene), scene.run.threads);
    const sim::PrepareSummary prep = s.prepare();
    const auto& g = s.world().grains();
    std::vector<sim::GrainInit> out;
    for (std::size_t k = 0; k < g.size(); ++k) out.push_back({g.x[k], g.y[k], g.radius[k], g.vx[k], g.vy[k], g.omega[k]});
    sim::write_grain_file(opts->pack, out);
    fmt::print("{} grains ({}) written to {}\n", out.size(),
               prep.packed ? fmt::format("packed at phi = {:.4f}, relaxed {:.3g} s", prep.packing.counts.packing_fraction,
                                         prep.relax_time)
                           : "from grains.file",
               opts->pack);
  });
}

}  // namespace chainscope::apps
